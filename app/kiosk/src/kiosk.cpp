#include "rosto/kiosk/kiosk.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <optional>
#include <ostream>
#include <thread>

#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/core/clock.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/layout.hpp"

namespace rosto::kiosk {

namespace {

constexpr double kFramePeriodS = 1.0 / 60;
constexpr const char* kInvitation = "Toque na tela para começar";

double residentMb() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    long resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096 / (1024 * 1024);
}

// A fictional value the demo types for a question: it passes the question's own checks.
std::string demoValue(const dialogue::Ask& ask) {
    switch (ask.kind) {
        case dialogue::InputKind::Digits: {
            if (ask.length > 0) {
                return std::string("123456789012345678").substr(0, static_cast<size_t>(ask.length));
            }
            const long long low = ask.min.value_or(1);
            const long long high = ask.max.value_or(low + 100);
            return std::to_string(low + (high - low) / 3);
        }
        case dialogue::InputKind::Cpf:
            return "52998224725";
        case dialogue::InputKind::Date:
            return "18122026";
        case dialogue::InputKind::DayOfMonth:
            return "15";
        case dialogue::InputKind::YesNo:
            return "1";
        case dialogue::InputKind::Code:
            return std::string("XK7P2QAB").substr(0, static_cast<size_t>(ask.length));
    }
    return "1";
}

struct Stats {
    std::vector<double> frameMs;
    int late = 0;
    int utterances = 0;
    double firstFrameWorstMs = 0;

    std::string line() const {
        std::vector<double> sorted = frameMs;
        std::sort(sorted.begin(), sorted.end());
        double mean = 0;
        for (const double v : sorted) {
            mean += v / static_cast<double>(sorted.size());
        }
        const double p99 = sorted.empty() ? 0 : sorted[sorted.size() * 99 / 100];
        const double worst = sorted.empty() ? 0 : sorted.back();
        char text[256];
        std::snprintf(text, sizeof text,
                      "kiosk stats: frames=%zu mean_ms=%.2f p99_ms=%.2f worst_ms=%.2f late=%d "
                      "rss_mb=%.1f utterances=%d first_frame_ms_worst=%.1f\n",
                      sorted.size(), mean, p99, worst, late, residentMb(), utterances,
                      firstFrameWorstMs);
        return text;
    }
};

}  // namespace

void runKiosk(const KioskInputs& in, const KioskOptions& o, std::ostream& out) {
    ui::Display::Options displayOptions;
    displayOptions.width = o.width;
    displayOptions.height = o.height;
    ui::Display display(displayOptions);
    const ui::Screen screen = display.screen();
    // Declared before the player, so destroyed after it: the audio callback reads these samples
    // until the player's stream is closed.
    std::optional<synth::Utterance> speaking;
    std::optional<synth::Utterance> retired;
    audio_output::PortAudioPlayer player(in.warn);
    const int hour = o.hour;
    dialogue::Engine engine(*in.script,
                            [hour] { return hour >= 0 ? hour : dialogue::terminalHour(); });
    synth::Renderer renderer(*in.base);
    synth::RgbaImage face = in.base->face;
    unsigned long faceVersion = 1;  // bumped whenever `face` is drawn anew
    std::unique_ptr<synth::SpeechSource> speech = in.makeSpeech();

    const double start = core::steadySeconds();
    const auto now = [start] { return core::steadySeconds() - start; };

    dialogue::Reply reply;  // the welcome screen
    reply.caption = kInvitation;
    std::string typed;
    bool lipReading = false;
    Stats stats;

    // Speech: one synthesis at a time in a worker; a newer reply supersedes an older one.
    std::future<synth::Utterance> synthesis;
    std::optional<std::string> waiting;  // text to synthesise once the worker is free
    double decidedAt = 0;
    synth::VisemeTrack track;
    bool mouthMoving = false;
    bool awaitingFirstFrame = false;
    const auto startSynthesis = [&](const std::string& text) {
        synthesis = std::async(std::launch::async, [&speech, text] { return speech->speak(text); });
    };
    const auto apply = [&](const dialogue::Reply& r) {
        if (r.node != reply.node || r.screen != reply.screen) {
            typed.clear();
        }
        reply = r;
        if (r.screen == dialogue::Reply::Screen::Welcome && r.caption.empty()) {
            reply.caption = kInvitation;
        }
        if (r.say.empty()) {
            return;
        }
        player.stop();
        decidedAt = now();
        if (synthesis.valid()) {
            waiting = r.say;
        } else {
            startSynthesis(r.say);
        }
    };
    const auto speakingNow = [&] { return mouthMoving && !player.finished(); };
    const auto handle = [&](dialogue::Event::Kind kind, const std::string& value) {
        apply(engine.handle({kind, value}, now()));
    };

    double nextDemoAt = 2;
    size_t demoTurn = 0;
    double previousFrame = now();
    ui::Layout layout;
    bool running = true;
    while (running) {
        const double t = now();
        // the customer
        for (const auto& e : display.poll()) {
            const bool typing = reply.input && reply.input->kind != dialogue::InputKind::YesNo;
            if (e.kind == ui::InputEvent::Kind::Quit) {
                running = false;
            } else if (e.kind == ui::InputEvent::Kind::Touch) {
                const auto hit = [&](const ui::Rect& r) {
                    return e.x >= r.x && e.x < r.right() && e.y >= r.y && e.y < r.bottom();
                };
                bool used = false;
                for (size_t i = 0; i < layout.options.size() && i < reply.choices.size(); ++i) {
                    if (hit(layout.options[i].rect)) {
                        handle(dialogue::Event::Kind::Key, reply.choices[i].key);
                        used = true;
                    }
                }
                if (!used && hit(layout.repeat)) {
                    handle(dialogue::Event::Kind::Repeat, "");
                } else if (!used && hit(layout.lipReadingToggle)) {
                    lipReading = !lipReading;
                } else if (!used && engine.onWelcomeScreen()) {
                    handle(dialogue::Event::Kind::Arrive, "");
                } else if (!used && speakingNow() && reply.bargeIn) {
                    player.stop();
                    handle(dialogue::Event::Kind::BargeIn, "");
                }
            } else if (e.key.size() == 2 && e.key[0] == 'F') {
                const size_t i = static_cast<size_t>(e.key[1] - '1');
                if (i < reply.choices.size()) {
                    handle(dialogue::Event::Kind::Key, reply.choices[i].key);
                }
            } else if (e.key == "Enter") {
                if (!typed.empty()) {
                    handle(dialogue::Event::Kind::Input, typed);
                }
            } else if (e.key == "Backspace") {
                if (!typed.empty()) {
                    typed.pop_back();
                }
            } else if (e.key == "Escape") {
                handle(dialogue::Event::Kind::Cancel, "");
            } else if (engine.onWelcomeScreen()) {
                handle(dialogue::Event::Kind::Arrive, "");
            } else if (typing && reply.choices.empty()) {
                typed += e.key;
            } else {
                handle(dialogue::Event::Kind::Key, e.key);
            }
        }
        // time passing
        if (const auto r = engine.tick(t)) {
            apply(*r);
        }
        // the demo customer acts once the attendant has finished speaking
        if (o.demo && !speakingNow() && !synthesis.valid() && t >= nextDemoAt) {
            const dialogue::Node* node = in.script->find(engine.currentNode());
            if (engine.onWelcomeScreen()) {
                display.simulateTouch(0.5, 0.3);
            } else if (reply.screen == dialogue::Reply::Screen::Handoff) {
                display.simulateKey("Escape");
            } else if (reply.input && node != nullptr && node->ask && reply.choices.empty()) {
                const std::string value = demoValue(*node->ask);
                if (value.find_first_not_of("0123456789") != std::string::npos) {
                    handle(dialogue::Event::Kind::Input, value);  // letters: the touch keyboard
                } else {
                    for (const char c : value) {
                        display.simulateKey(std::string(1, c));
                    }
                    display.simulateKey("Enter");
                }
            } else if (!reply.choices.empty()) {
                const size_t i = demoTurn++ % reply.choices.size();
                display.simulateKey("F" + std::to_string(i + 1));
            }
            nextDemoAt = t + 1.5;
        }
        // speech made in the worker starts playing
        if (synthesis.valid() &&
            synthesis.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            try {
                synth::Utterance u = synthesis.get();
                if (waiting) {
                    startSynthesis(*waiting);
                    waiting.reset();
                } else {
                    // the old samples stay alive until play() has closed the old stream
                    retired = std::move(speaking);
                    speaking = std::move(u);
                    track = synth::buildVisemeTrack(speaking->phones, *in.tables);
                    player.play(*speaking);
                    retired.reset();
                    mouthMoving = true;
                    ++stats.utterances;
                    awaitingFirstFrame = true;
                }
            } catch (const std::exception& e) {
                if (in.warn) {
                    in.warn(std::string("speech: ") + e.what());
                }
            }
        }
        // the face: the mouth on the audio clock while speaking, else at rest
        std::optional<double> heard;
        if (speakingNow()) {
            heard = player.heardMs();
            renderer.renderFrame(synth::poseAt(track, *in.base, *heard), face);
            ++faceVersion;
            if (awaitingFirstFrame) {
                stats.firstFrameWorstMs = std::max(stats.firstFrameWorstMs, (t - decidedAt) * 1000);
                awaitingFirstFrame = false;
            }
        } else if (mouthMoving) {
            face = in.base->face;
            ++faceVersion;
            mouthMoving = false;
        }
        // the screen
        ui::LayoutRequest request;
        request.screen = screen;
        request.faceWidth = in.base->face.width;
        request.faceHeight = in.base->face.height;
        request.options = static_cast<int>(reply.choices.size());
        request.entryField = reply.input && reply.choices.empty();
        request.lipReading = lipReading;
        layout = ui::layOut(request);
        ui::Frame frame;
        frame.face = &face;
        frame.faceVersion = faceVersion;
        frame.faceSource = layout.faceSource;
        frame.faceRect = layout.face;
        frame.caption = reply.caption;
        if (heard && speaking && reply.caption == speaking->text) {
            for (const auto& w : speaking->words) {
                if (w.startMs <= *heard) {
                    frame.highlightOffset = w.textOffset;
                    frame.highlightLength = w.textLength;
                }
            }
        }
        frame.captionRect = layout.captions;
        frame.captionFontPx = layout.captionFontPx;
        frame.textFontPx = layout.textFontPx;
        for (size_t i = 0; i < layout.options.size(); ++i) {
            frame.buttons.push_back(
                {layout.options[i].rect, reply.choices[i].label, layout.options[i].sideKey});
        }
        frame.buttons.push_back({layout.repeat, "Repetir", ""});
        frame.buttons.push_back(
            {layout.lipReadingToggle, lipReading ? "Leitura labial: sim" : "Leitura labial", ""});
        if (request.entryField) {
            std::string shown;
            for (const char c : typed) {
                shown += reply.input->secret ? std::string("•") : std::string(1, c);
            }
            frame.entry = shown;
            frame.entryRect = layout.entry;
        }
        display.show(frame);
        // pacing: the display's vsync where there is one, else sleep to the next refresh
        const double done = now();
        if (done - previousFrame < kFramePeriodS) {
            std::this_thread::sleep_for(
                std::chrono::duration<double>(kFramePeriodS - (done - previousFrame)));
        }
        const double shownAt = now();
        stats.frameMs.push_back((shownAt - previousFrame) * 1000);
        if (shownAt - previousFrame > 1.5 * kFramePeriodS) {
            ++stats.late;
        }
        previousFrame = shownAt;
        if (o.runForS > 0 && shownAt >= o.runForS) {
            running = false;
        }
    }
    if (synthesis.valid()) {
        synthesis.wait();
    }
    player.stop();
    if (!o.screenshot.empty()) {
        display.saveScreenshot(o.screenshot);
    }
    if (o.stats) {
        out << stats.line();
    }
}

}  // namespace rosto::kiosk
