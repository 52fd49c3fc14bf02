#pragma once

// The kiosk: the dialogue engine, speech, the face in sync with the audio clock, and the screen,
// in one loop. The loop alone draws on the display; speech is made in a worker thread (what is
// wanted now first, then the likely next prompts), so a frame never waits for it; the audio stream
// stays open for the whole run and its clock drives the mouth and the captions.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "rosto/core/clock.hpp"
#include "rosto/core/log.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/mood.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/dialogue/wording.hpp"
#include "rosto/kiosk/kiosk_config.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/synth/expression.hpp"
#include "rosto/synth/gaze.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::ui {
class Display;
struct Frame;
struct Layout;
struct Screen;
}  // namespace rosto::ui

namespace rosto::kiosk {

// The face's expression for a screen's mood.
synth::Expression expressionOf(dialogue::Mood mood);

struct KioskOptions {
    bool demo = false;                    // plays the script by itself: options, fictional input
    int passes = 0;                       // demo: stop after this many customers (0: never)
    core::Seconds runFor{0};              // 0: until closed
    std::filesystem::path screenshot;     // the last frame, as PNG, at the end
    std::filesystem::path screenshotDir;  // one PNG of each screen, mid-sentence
    std::filesystem::path record;         // the session as MP4, picture and sound
    bool stats = false;                   // one line of figures at the end
    int hour = -1;                        // the hour for {saudacao}; -1: the terminal's clock
    bool pace = true;                     // wait for the next refresh (false: tests step freely)
    int volumeLevel = 0;      // 1..kVolumeLevels at start and after each customer; 0: the default
    double screenInches = 0;  // the screen's diagonal (kiosk.conf), for keys at their real size;
                              // 0: the 96-dpi reference
    bool spokenNavigation = false;  // each session starts with it on (a headphone terminal)
    bool keyClick = false;          // a click for each on-screen key touched
    // The head moves with the speech and sways a little when silent (less in the lip-reading
    // mode), the eyes rest on the customer and glance at the panel when options appear; false:
    // the still face, only the mouth, the blinks and the breath move.
    bool headMotion = true;
    // The face's expression follows the screen's mood (dialogue::moodOf): a smile at the welcome,
    // the greeting and the goodbye, attention while a question waits, concern on an error way;
    // false: neutral.
    bool expressions = true;
    // Each frame's head pose and each utterance's phrase ends, tab-separated, for measuring the
    // motion (no customer data: poses and times only); "" none.
    std::filesystem::path headLog;
    // the fleet figures (Prometheus text format), rewritten once a minute and at the end
    std::filesystem::path metricsFile;
};

// What the kiosk needs from outside: the script, the image base and its tables, a way to make
// speech (eSpeak NG with the presenter's voice, in production; `slow` for lip-reading mode), the
// screen, the audio output and the clock. The kiosk makes none of these itself.
struct KioskDependencies {
    ui::Display* display = nullptr;         // open for the kiosk's whole life
    playback::AudioClock* audio = nullptr;  // its stream open ahead of the first sentence
    const dialogue::Script* script = nullptr;
    const dialogue::Wording* wording = nullptr;  // the attendant's own words
    const synth::ImageBase* base = nullptr;
    const synth::PhoneticTables* tables = nullptr;
    const synth::RgbaImage* logo = nullptr;  // the script's look.logo, decoded; nullptr: none
    std::function<std::unique_ptr<synth::SpeechSource>(bool slow)> makeSpeech;
    // For a drawn presenter: `base` drawn `scale` times larger (the kiosk asks when the screen
    // shows the face larger than `base` is); empty for a photographic base.
    std::function<synth::ImageBase(double scale)> drawBaseAt;
    int sampleRate = 22050;  // of the speech, for a recording's sound
    core::Clock clock = core::steadySeconds;
    core::WarningSink warn;
    // One-line records for the operator's log (the journal): the start, each utterance with its
    // A/V figures, timeouts, customers' sessions ending, the stop. Node names and figures only:
    // never what a customer typed or what was said back to them. Empty: none.
    core::JournalSink log;
    // Called once for every frame shown (the service's watchdog: a hung loop stops calling it).
    std::function<void()> heartbeat;
    // Asked once a frame: true ends the session cleanly (a SIGTERM); empty: never.
    std::function<bool()> stopRequested;
    // The terminal's systems a script's calls and waits ask (kiosk.conf `host`); nullptr: the
    // script's demo data answers them, as the offline demo does.
    dialogue::Host* host = nullptr;
};

double volumeGain(int level);

class Kiosk {
  public:
    // std::invalid_argument without a display, an audio output, a script, a base or tables.
    Kiosk(const KioskDependencies& inputs, const KioskOptions& options);
    ~Kiosk();
    Kiosk(const Kiosk&) = delete;
    Kiosk& operator=(const Kiosk&) = delete;

    // One frame: input, time, speech, face, screen. False when the kiosk should stop (closed,
    // --run-for passed, the demo's passes done).
    bool step();
    // The last screenshot, the recording put in place, the stats line.
    void finish(std::ostream& out);

    // Inspection, for tests.
    ui::Display& display();
    const dialogue::Engine& engine() const;
    const dialogue::Reply& shownReply() const;  // what the screen shows now
    const ui::Frame& lastFrame() const;
    const ui::Layout& layout() const;
    bool speaking() const;                      // an utterance is being heard
    bool preparing() const;                     // a reply's speech is being made
    const synth::Utterance* utterance() const;  // the latest played, nullptr before
    const std::string& said() const;            // the text of the latest utterance played
    int utterances() const;
    bool lipReading() const;
    synth::HeadPose headPose() const;      // the head's in the last frame (still: head_motion off)
    synth::Expression expression() const;  // the face's in the last frame
    synth::Gaze gaze() const;              // the eyes' in the last frame (ahead: none moved)
    int volumeLevel() const;
    int passes() const;  // customers served (returns to the welcome screen)
    // A frame each refresh: the display's own rate where it reports one the loop can keep.
    core::Seconds framePeriod() const;
    // Ready utterances kept that carry something of a customer (a slot, a read-back).
    size_t personalSpeechKept() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A screen of `width` × `height` pixels and `diagonalInches` (0: the 96-dpi reference).
ui::Screen screenOf(int width, int height, double diagonalInches);

// One tab-separated line per element of each screen of `script` on `screen`: "node element
// label x y w h", element one of face, caption, entry, option, key, utility; the welcome
// screen first, a question's read-back as "NODE:confirmar", the question before a session is
// given up as "mais_tempo". `base` is the presenter as loaded.
void printLayout(const dialogue::Script& script, const dialogue::Wording& wording,
                 const synth::ImageBase& base, const ui::Screen& screen, std::ostream& out);

// Runs a kiosk until it stops; writes the stats line to `out`.
void runKiosk(const KioskDependencies& inputs, const KioskOptions& options, std::ostream& out);

}  // namespace rosto::kiosk
