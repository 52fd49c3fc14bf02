#pragma once

// The kiosk stepped frame by frame on a clock of the test's own: real SDL (its dummy driver,
// software rendering), real eSpeak NG, the real dialogue engine and the built-in presenter.
// Input goes in through SDL's event queue, as the hardware's would.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/kiosk/kiosk.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/keys.hpp"
#include "support/speech.hpp"
#include "support/tables.hpp"
#include "support/wording.hpp"

namespace rosto::kiosk {

// Silent audio on the test's clock that remembers what the kiosk asked of it.
class TestAudio : public playback::WallClockAudio {
  public:
    TestAudio(core::Clock clock, int& stops, double& gain)
        : WallClockAudio(std::move(clock)), stops_(stops), gain_(gain) {}
    void stop() override {
        ++stops_;
        WallClockAudio::stop();
    }
    void setVolume(double gain) override { gain_ = gain; }

  private:
    int& stops_;
    double& gain_;
};

inline const synth::PhoneticTables& tables() {
    return test::shippedTables();
}

inline const synth::ImageBase& presenter() {
    static const synth::ImageBase b =
        synth::loadImageBase(std::string(ROSTO_BUILT_PRESENTER_DIR), tables());
    return b;
}

inline dialogue::Script script(const std::string& name) {
    dialogue::LoadResult r =
        dialogue::loadScript(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/" + name);
    EXPECT_TRUE(r.script.has_value());
    return std::move(*r.script);
}

// The button of `frame` whose label is `label`; nullptr where there is none.
inline const ui::ButtonView* buttonLabelled(const ui::Frame& frame, const std::string& label) {
    for (const auto& b : frame.buttons) {
        if (b.label == label) {
            return &b;
        }
    }
    return nullptr;
}

struct Harness {
    explicit Harness(const std::string& scriptName = "banco.yaml", int width = 1920,
                     int height = 1080, KioskOptions options = {}, bool realAudio = false,
                     dialogue::Host* host = nullptr)
        : dialogue(script(scriptName)) {
        ::setenv("SDL_VIDEODRIVER", "dummy", 1);
        ui::Display::Options screen;
        screen.width = width;
        screen.height = height;
        display = std::make_unique<ui::Display>(screen);
        if (realAudio) {
            auto player = std::make_unique<audio_output::PortAudioPlayer>(
                [this](const std::string& w) { warnings.push_back(w); });
            player->prepare(22050);
            audio = std::move(player);
        } else {
            audio = std::make_unique<TestAudio>([this] { return core::Seconds(now); }, stops, gain);
        }
        KioskDependencies in;
        in.display = display.get();
        in.audio = audio.get();
        in.script = &dialogue;
        in.wording = &test::shippedWording();
        in.base = &presenter();
        in.tables = &tables();
        in.makeSpeech = [](bool slow) {
            espeak::VoiceSettings v;
            v.variant = "f3";
            v.rateWpm = slow ? 115 : 165;
            return std::make_unique<espeak::EspeakSpeech>(test::speech(v));
        };
        in.clock = [this] { return core::Seconds(now); };
        in.warn = [this](const std::string& w) { warnings.push_back(w); };
        in.log = [this](const std::string& line) { log.push_back(line); };
        in.heartbeat = [this] { ++heartbeats; };
        in.stopRequested = [this] { return stopNow; };
        in.host = host;
        options.hour = 10;
        options.pace = false;
        kiosk = std::make_unique<Kiosk>(in, options);
    }

    // One frame, the clock moved on by `dt` (not while speech is being made: the test's time
    // stands still until the worker has it, as a fast machine's would).
    bool step(double dt = 1.0 / 60) {
        while (kiosk->preparing()) {
            kiosk->step();
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        now += dt;
        return kiosk->step();
    }
    // Steps until `done` (or `seconds` of the test's time); true if it happened.
    template <typename F>
    bool stepUntil(F done, double seconds, double dt = 1.0 / 60) {
        for (double end = now + seconds; now < end;) {
            if (done()) {
                return true;
            }
            step(dt);
        }
        return done();
    }
    // Until the attendant is silent and awaits no answer from the terminal's systems (a call's
    // words, then the answer's).
    bool speakUntilDone() {
        for (int reply = 0; reply < 8; ++reply) {
            stepUntil([&] { return kiosk->speaking(); }, 5);
            if (!stepUntil([&] { return !kiosk->speaking() && !kiosk->preparing(); }, 30)) {
                return false;
            }
            if (!kiosk->engine().awaitedCall()) {
                return true;
            }
            stepUntil([&] { return !kiosk->engine().awaitedCall(); }, 60, 0.05);
        }
        return false;
    }
    // banco: a customer arrives, chooses Saldo (F1) and types `account` with Enter; true once
    // its read-back has been said.
    bool typeTheAccount(const char* account) {
        kiosk->display().simulateTouch(0.5, 0.3);
        step();
        if (!speakUntilDone()) {
            return false;
        }
        press("F1");
        step();
        if (!speakUntilDone()) {
            return false;
        }
        for (const char* c = account; *c != 0; ++c) {
            press(std::string(1, *c));
            step();
        }
        press("Enter");
        step();
        return speakUntilDone();
    }
    // A key by the product's name for it ("F2", "7", "Enter").
    void press(std::string_view name) {
        const auto key = ui::keyNamed(name);
        ASSERT_TRUE(key.has_value()) << name;
        kiosk->display().simulateKey(*key);
    }
    void touch(const ui::Rect& r) {
        const double w = width();
        const double h = height();
        kiosk->display().simulateTouch((r.x + r.width / 2.0) / w, (r.y + r.height / 2.0) / h);
    }
    int width() const { return kiosk->display().screen().width; }
    int height() const { return kiosk->display().screen().height; }

    dialogue::Script dialogue;
    std::unique_ptr<ui::Display> display;
    std::unique_ptr<playback::AudioClock> audio;
    double now = 0;
    int stops = 0;
    double gain = -1;
    std::vector<std::string> warnings;
    std::vector<std::string> log;
    int heartbeats = 0;
    bool stopNow = false;
    std::unique_ptr<Kiosk> kiosk;
};

}  // namespace rosto::kiosk
