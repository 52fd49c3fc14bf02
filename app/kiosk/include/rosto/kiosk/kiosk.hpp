#pragma once

// The kiosk: the dialogue engine, speech, the face in sync with the audio clock, and the screen,
// in one loop. The loop owns the display; speech is synthesised in a worker thread so that a
// frame never waits for it.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "rosto/core/log.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::kiosk {

struct KioskOptions {
    int width = 0;  // 0: full screen
    int height = 0;
    bool demo = false;                 // plays the script by itself: options and fictional input
    double runForS = 0;                // 0: until closed
    std::filesystem::path screenshot;  // the last frame, as PNG, at the end
    bool stats = false;                // one line of figures at the end
    int hour = -1;                     // the hour for {saudacao}; -1: the terminal's clock
};

// What the kiosk needs from outside: the script, the image base and its tables, and a way to
// make speech (eSpeak NG with the presenter's voice, in production).
struct KioskInputs {
    const dialogue::Script* script = nullptr;
    const synth::ImageBase* base = nullptr;
    const synth::PhoneticTables* tables = nullptr;
    std::function<std::unique_ptr<synth::SpeechSource>()> makeSpeech;
    core::WarningSink warn;
};

// Runs until the window is closed or `runForS` passes; writes the stats line to `out`.
void runKiosk(const KioskInputs& inputs, const KioskOptions& options, std::ostream& out);

}  // namespace rosto::kiosk
