// The kiosk's small parts, from its own folder: the --stats figures, the breathing, the demo's
// typing.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "customer_session.hpp"
#include "demo_customer.hpp"
#include "entry.hpp"
#include "fleet_figures.hpp"
#include "frame_stats.hpp"
#include "idle_life.hpp"
#include "playing_speech.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/host.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/playback/audio_clock.hpp"
#include "speech_worker.hpp"
#include "support/synthetic_base.hpp"
#include "support/tables.hpp"
#include "support/wording.hpp"

namespace rosto::kiosk {
namespace {

double figure(const std::string& line, const std::string& name) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(line, m, std::regex(" " + name + "=([0-9.]+)"))) << line;
    return m.empty() ? -1 : std::stod(m[1]);
}

TEST(FrameStats, MeanP99AndWorstOfTheFrameTimes) {
    FrameStats stats;
    for (int i = 0; i < 98; ++i) {
        stats.frameMs.push_back(10);
    }
    stats.frameMs.push_back(50);
    stats.frameMs.push_back(90);
    stats.avMs = {2, 4, 9};
    stats.wallClockUtterances = 1;
    const std::string line = stats.line(3, 2);
    EXPECT_DOUBLE_EQ(figure(line, "frames"), 100);
    EXPECT_NEAR(figure(line, "mean_ms"), (98 * 10 + 50 + 90) / 100.0, 0.005);
    EXPECT_NEAR(figure(line, "p99_ms"), 90, 0.005);  // the 99th of 100 sorted, counted from 0
    EXPECT_NEAR(figure(line, "worst_ms"), 90, 0.005);
    EXPECT_DOUBLE_EQ(figure(line, "utterances"), 3);
    EXPECT_NEAR(figure(line, "av_mean_ms"), 5, 0.05);
    EXPECT_NEAR(figure(line, "av_worst_ms"), 9, 0.05);
    EXPECT_DOUBLE_EQ(figure(line, "wall_clock_utterances"), 1);
    EXPECT_DOUBLE_EQ(figure(line, "passes"), 2);
}

// Speech made by hand: each text takes as long as the test says (`release`), and the
// utterance's samples count its characters.
struct HeldSpeech {
    std::mutex mutex;
    std::condition_variable changed;
    bool held = false;
    int started = 0;

    SpeechWorker::MakeSpeech maker() {
        return [this](bool) -> std::unique_ptr<synth::SpeechSource> {
            struct Source : synth::SpeechSource {
                HeldSpeech* owner;
                explicit Source(HeldSpeech* o) : owner(o) {}
                synth::Utterance speak(const std::string& text, std::stop_token) override {
                    std::unique_lock<std::mutex> lock(owner->mutex);
                    ++owner->started;
                    owner->changed.notify_all();
                    owner->changed.wait(lock, [this] { return !owner->held; });
                    synth::Utterance u;
                    u.sampleRate = 22050;
                    u.text = text;
                    u.samples.assign(text.size(), 1);
                    return u;
                }
            };
            return std::make_unique<Source>(this);
        };
    }
    void hold(bool on) {
        const std::lock_guard<std::mutex> lock(mutex);
        held = on;
        changed.notify_all();
    }
    void waitStarted(int n) {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return started >= n; });
    }
};

template <typename Done>
bool within(double seconds, Done done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
        if (std::chrono::steady_clock::now() > end) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

TEST(SpeechWorker, ForgetsWhatCarriesTheCustomerAndKeepsTheRest) {
    HeldSpeech speech;
    SpeechWorker worker(speech.maker(), nullptr);
    worker.prefetch({{"Bom dia!", false}, {"A conta com final 3 1.", true}}, false);
    ASSERT_TRUE(within(10, [&] { return worker.kept(false) == 2; }));
    EXPECT_EQ(worker.kept(true), 1u);
    worker.forgetPersonal();
    EXPECT_EQ(worker.kept(true), 0u);
    EXPECT_EQ(worker.kept(false), 1u);
    EXPECT_NE(worker.ready("Bom dia!", false), nullptr);
    EXPECT_EQ(worker.ready("A conta com final 3 1.", false), nullptr);
}

// The goodbye that reads values back is often being made ahead when the session ends: it is
// not kept, and asked for at once afterwards it is made anew, not folded into the abandoned job
// (which the kiosk would wait for for ever).
TEST(SpeechWorker, ASentenceForgottenWhileBeingMadeIsMadeAnewWhenAskedFor) {
    HeldSpeech speech;
    speech.hold(true);
    SpeechWorker worker(speech.maker(), nullptr);
    worker.prefetch({{"Saldo da conta com final 3 1. Até logo!", true}}, false);
    speech.waitStarted(1);
    worker.forgetPersonal();
    worker.request("Saldo da conta com final 3 1. Até logo!", false, true);
    speech.hold(false);
    EXPECT_TRUE(within(10, [&] {
        return worker.ready("Saldo da conta com final 3 1. Até logo!", false) != nullptr;
    }));
    EXPECT_EQ(worker.made(), 1u) << "the abandoned one is not counted as made";
}

TEST(IdleLife, BreathingRaisesTheHeadByAtMostItsDepthOnceAPeriod) {
    double lowest = 2, highest = 0;
    for (double t = 0; t < IdleLife::kBreathPeriodS; t += 0.01) {
        const double z = IdleLife::breathZoom(t);
        lowest = std::min(lowest, z);
        highest = std::max(highest, z);
    }
    EXPECT_NEAR(lowest, 1.0, 1e-9);
    EXPECT_NEAR(highest, 1.0 + IdleLife::kBreathZoom, 1e-7);
    EXPECT_NEAR(IdleLife::breathZoom(IdleLife::kBreathPeriodS / 2), 1.0 + IdleLife::kBreathZoom,
                1e-12);
    EXPECT_NEAR(IdleLife::breathZoom(IdleLife::kBreathPeriodS), 1.0, 1e-12);
}

// The demo's fictional input is what each question of the shipped scripts accepts.
// Issue 47: a blink due while a viseme a lip reader needs is on the mouth waits for it to pass,
// then lasts its whole length; none is lost.
TEST(IdleLife, ABlinkDueOverALipReadingKeyWaitsAndLastsItsWholeLength) {
    IdleLife free(11), held(11);
    const auto mayStart = [](double t) { return std::fmod(t, 1.0) >= 0.6; };
    int freeBlinks = 0, heldBlinks = 0;
    bool freeWas = false, heldWas = false;
    int closedFrames = 0;
    std::vector<int> lengths;
    for (int i = 0; i < 60 * 60; ++i) {
        const double t = i / 60.0;
        const bool f = free.eyesClosed(t);
        const bool h = held.eyesClosed(t, mayStart(t));
        freeBlinks += f && !freeWas;
        if (h && !heldWas) {
            ++heldBlinks;
            EXPECT_TRUE(mayStart(t)) << "a blink started at " << t << " s";
        }
        if (!h && heldWas) {
            lengths.push_back(closedFrames);
        }
        closedFrames = h ? closedFrames + 1 : 0;
        freeWas = f, heldWas = h;
    }
    EXPECT_GE(freeBlinks, 10);
    EXPECT_NEAR(heldBlinks, freeBlinks, 1) << "deferred, not dropped";
    ASSERT_FALSE(lengths.empty());
    for (const int n : lengths) {
        EXPECT_GE(n, 8) << "its whole 150 ms";  // at 60 Hz, 9 frames
    }
    // the shipped tables' keys a lip reader needs, found near the time the mouth shows
    synth::VisemeTrack track;
    const synth::PhoneticTables& tables = test::shippedTables();
    track.keys = {{0, tables.restViseme()},
                  {200, *tables.findViseme("a")},
                  {400, *tables.findViseme("p1")},
                  {600, *tables.findViseme("a")}};
    EXPECT_FALSE(lipReadingKeyWithin(track, tables, 100, 300));
    EXPECT_TRUE(lipReadingKeyWithin(track, tables, 300, 450));
    EXPECT_FALSE(lipReadingKeyWithin(track, tables, 401, 700));
}

TEST(DemoCustomer, TypesValuesEveryShippedQuestionAccepts) {
    int asks = 0;
    for (const char* name : {"banco.yaml", "aeroporto.yaml", "clinica.yaml"}) {
        const dialogue::LoadResult r =
            dialogue::loadScript(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/" + name);
        ASSERT_TRUE(r.script.has_value()) << name;
        for (const auto& node : r.script->nodes) {
            if (!node.ask) {
                continue;
            }
            ++asks;
            const dialogue::Ask& ask = *node.ask;
            const std::string value = dialogue::demoAnswerOf(ask);
            if (ask.length > 0) {
                EXPECT_EQ(value.size(), static_cast<size_t>(ask.length))
                    << name << " " << node.name;
            }
            if (ask.kind == dialogue::InputKind::Digits && (ask.min || ask.max)) {
                const long long v = std::stoll(value);
                EXPECT_GE(v, ask.min.value_or(v)) << name << " " << node.name;
                EXPECT_LE(v, ask.max.value_or(v)) << name << " " << node.name;
            }
        }
    }
    EXPECT_GE(asks, 5);
}

// Choosing options in turn never reaches the goodbye of this script (at <b> the turn is always
// even: back to the menu); after its dozen actions the demo must take the shortest way there,
// menu → a → b → fim, so that the pass ends.
TEST(DemoCustomer, AfterItsActionsTakesTheShortestWayToTheEnd) {
    const dialogue::LoadResult loaded = dialogue::parseScript(R"(
service: Teste
start: menu
nodes:
  menu:
    say: "Menu."
    options:
      - { key: 1, label: "A", next: a }
      - { key: 2, label: "Menu", next: menu }
  a:
    say: "A."
    options:
      - { key: 1, label: "Menu", next: menu }
      - { key: 2, label: "B", next: b }
  b:
    say: "B."
    options:
      - { key: 1, label: "Menu", next: menu }
      - { key: 2, label: "Fim", next: fim }
  fim:
    end: true
    say: "Até logo!"
)",
                                                              "teste.yaml", ".");
    ASSERT_TRUE(loaded.ok()) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].format());
    const dialogue::Script& script = *loaded.script;
    dialogue::Engine engine(script, test::shippedWording(), [] { return 9; });
    DemoCustomer customer(script);
    dialogue::Reply reply;
    std::vector<std::string> path;
    core::Seconds t{0};
    int actions = 0;
    for (; actions < 40; ++actions) {
        t += core::Seconds(10);
        const DemoAction a = customer.next(reply, engine, t);
        if (a.kind == DemoAction::Kind::Arrive) {
            reply = engine.handle({dialogue::Event::Kind::Arrive, ""}, t);
        } else {
            ASSERT_EQ(a.kind, DemoAction::Kind::Choose) << "at action " << actions;
            ASSERT_LT(a.choice, reply.choices.size());
            reply = engine.handle({dialogue::Event::Kind::Key, reply.choices[a.choice].key}, t);
        }
        path.push_back(reply.node);
        if (engine.onWelcomeScreen()) {
            break;
        }
    }
    ASSERT_TRUE(engine.onWelcomeScreen()) << "the pass did not end in 40 actions";
    ASSERT_GE(path.size(), 4u);
    EXPECT_EQ(std::vector<std::string>(path.end() - 3, path.end()),
              (std::vector<std::string>{"a", "b", "fim"}));
    EXPECT_LE(actions, DemoCustomer::kActionsPerPass + 4);
}

// The demo shows what a terminal meets: in each of its passes over a shipped script, one call at
// least is answered with something other than ok (not found, refused, the host down), and the
// script's branch for it is walked. The engine, the demo customer and the demo data, as the
// kiosk wires them, without the screen.
TEST(DemoCustomer, MeetsAnErrorBranchInEveryPass) {
    for (const char* name : {"banco.yaml", "aeroporto.yaml", "clinica.yaml"}) {
        SCOPED_TRACE(name);
        const dialogue::LoadResult r =
            dialogue::loadScript(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/" + name);
        ASSERT_TRUE(r.script.has_value());
        dialogue::Engine engine(*r.script, test::shippedWording(), [] { return 10; });
        dialogue::DemoAnswers answers(*r.script);
        DemoCustomer customer(*r.script);
        dialogue::Reply reply;
        std::string typed;
        std::vector<std::vector<std::string>> outcomesByPass(1);
        core::Seconds t{0};
        for (int step = 0; step < 3000 && outcomesByPass.size() <= 4; ++step) {
            t += core::Seconds(2);
            const DemoAction a = customer.next(reply, engine, t);
            const bool wasInASession = !engine.onWelcomeScreen();
            switch (a.kind) {
                case DemoAction::Kind::Wait:  // the kiosk's frames give the engine its time
                    if (engine.onWelcomeScreen()) {
                        reply = dialogue::Reply{};  // the goodbye heard: the welcome screen
                    } else if (std::optional<dialogue::Reply> later = engine.tick(t)) {
                        reply = *later;
                    }
                    continue;
                case DemoAction::Kind::Arrive:
                    reply = engine.handle({dialogue::Event::Kind::Arrive, ""}, t);
                    break;
                case DemoAction::Kind::Choose:
                    ASSERT_LT(a.choice, reply.choices.size());
                    reply =
                        engine.handle({dialogue::Event::Kind::Key, reply.choices[a.choice].key}, t);
                    break;
                case DemoAction::Kind::Type:
                    typed += a.character;
                    continue;
                case DemoAction::Kind::Confirm:
                    reply = engine.handle({dialogue::Event::Kind::Input, typed}, t);
                    typed.clear();
                    break;
                case DemoAction::Kind::BackToStart:
                    reply = engine.handle({dialogue::Event::Kind::Cancel, ""}, t);
                    break;
            }
            while (reply.call) {
                const dialogue::HostRequest request = *reply.call;
                const dialogue::HostAnswer answer =
                    answers.answerFor(request.service, request.sent).first;
                outcomesByPass.back().push_back(request.service + ":" + answer.outcome);
                const std::optional<dialogue::Reply> next = engine.answered(request.id, answer, t);
                ASSERT_TRUE(next.has_value()) << request.service;
                reply = *next;
            }
            if (wasInASession && engine.onWelcomeScreen()) {
                outcomesByPass.emplace_back();
            }
        }
        ASSERT_GT(outcomesByPass.size(), 4u) << "four passes did not end in 3000 steps";
        for (size_t pass = 0; pass < 4; ++pass) {
            const auto& outcomes = outcomesByPass[pass];
            EXPECT_TRUE(
                std::any_of(outcomes.begin(), outcomes.end(),
                            [](const std::string& o) { return o.substr(o.find(':') + 1) != "ok"; }))
                << "pass " << pass + 1 << " met only: " << ::testing::PrintToString(outcomes);
        }
    }
}

// Every figure is written whole, in the text format node_exporter reads: a HELP and a TYPE line,
// then the value (a fixed-size line once cut the longest counter's value off).
TEST(FleetFigures, EveryFigureIsAWholeLineOfTheTextFormat) {
    FleetFigures f;
    f.utterances = 12;
    f.wallClockUtterances = 3;
    f.avWorstMs = 16.54;
    f.calls[{"saldo", "ok"}] = {2, 1.5};
    f.calls[{"notas_retiradas_do_dispensador_de_cedulas", "timeout"}] = {1, 8.0};
    const std::string text = f.text();
    EXPECT_THAT(text, ::testing::HasSubstr("\nrosto_utterances_total 12\n"));
    EXPECT_THAT(text, ::testing::HasSubstr("\nrosto_audio_device_losses_total 3\n"));
    EXPECT_THAT(text, ::testing::HasSubstr("\nrosto_av_worst_ms 16.5\n"));
    EXPECT_THAT(text,
                ::testing::HasSubstr(
                    "\nrosto_host_call_seconds_total{service=\"saldo\",outcome=\"ok\"} 1.500\n"));
    EXPECT_THAT(text, ::testing::HasSubstr("\nrosto_host_calls_total{service=\"notas_retiradas_do_"
                                           "dispensador_de_cedulas\",outcome=\"timeout\"} 1\n"));
    std::istringstream lines(text);
    const std::regex comment("# (HELP [a-z_]+ .+|TYPE [a-z_]+ (counter|gauge))");
    const std::regex sample("[a-z_]+(\\{service=\"[a-z_]+\",outcome=\"[a-z_]+\"\\})? [0-9.]+");
    int samples = 0;
    for (std::string line; std::getline(lines, line);) {
        const bool isSample = std::regex_match(line, sample);
        samples += isSample ? 1 : 0;
        EXPECT_TRUE(isSample || std::regex_match(line, comment)) << line;
    }
    EXPECT_EQ(samples, 7 + 4);
    EXPECT_EQ(text.back(), '\n');
}

// Every way a session ends goes through end(): the customer's choices give way to the
// operator's, what they typed is wiped, and a second end() (the goodbye, then the welcome
// screen) counts nothing more.
TEST(CustomerSession, EndPutsTheOperatorsSettingsBackOnce) {
    CustomerSession customer(true, 4);
    EXPECT_FALSE(customer.end()) << "no session under way";
    customer.begin();
    customer.lipReading = true;
    customer.spokenNavigation = false;
    customer.curtain = true;
    customer.volume = 8;
    customer.typed.append("4821");
    EXPECT_TRUE(customer.end());
    EXPECT_FALSE(customer.lipReading);
    EXPECT_TRUE(customer.spokenNavigation) << "a headphone terminal's start";
    EXPECT_FALSE(customer.curtain);
    EXPECT_EQ(customer.volume, 4);
    EXPECT_TRUE(customer.typed.empty());
    EXPECT_FALSE(customer.end());
}

// The curtain comes down as a headphone terminal's session begins, and one the customer lowered
// on the welcome screen (spoken navigation turned on there) stays down when it begins.
TEST(CustomerSession, TheCurtainIsDownBehindAHeadphoneSessionAndStaysDownWhenLowered) {
    CustomerSession headphones(true, 6);
    EXPECT_FALSE(headphones.curtain) << "the welcome screen is lit";
    headphones.begin();
    EXPECT_TRUE(headphones.curtain);
    headphones.end();
    EXPECT_FALSE(headphones.curtain);
    CustomerSession plain(false, 6);
    plain.spokenNavigation = true;
    plain.curtain = true;  // the / key on the welcome screen
    plain.begin();
    EXPECT_TRUE(plain.curtain);
}

// The utterance's facts are asked of the sync that plays it: heard all when the sync has heard
// it, the prompt's decision given once after that (never for a tone), the first frame once,
// and a personal sentence wiped and dropped when the customer goes.
TEST(PlayingSpeech, AsksTheSyncAndGivesEachMomentOnce) {
    const synth::PhoneticTables& tables = test::shippedTables();
    const synth::ImageBase base = test::makeSyntheticBase(tables, {120, 120, 20, 30, 80, 70});
    double now = 10;
    playback::WallClockAudio audio([&] { return core::Seconds(now); });
    playback::SpeechInSync sync(base, tables.restViseme(), audio,
                                [&] { return core::Seconds(now); });
    PlayingSpeech speech(sync);
    auto u = std::make_shared<synth::Utterance>();
    u->sampleRate = 22050;
    u->samples.assign(22050 / 2, 1000);  // half a second
    synth::VisemeTrack track;
    track.endMs = 500;
    speech.start(u, track, core::Seconds(9), "Saldo de R$ 87,40.", true, "saldo");
    EXPECT_TRUE(speech.speakingNow());
    EXPECT_FALSE(speech.takePromptHeard()) << "still being said";
    const auto first = speech.takeFirstFrame(core::Seconds(10.05));
    ASSERT_TRUE(first);
    EXPECT_NEAR(first->count(), 1050, 1e-6);
    EXPECT_FALSE(speech.takeFirstFrame(core::Seconds(10.1)));
    now += 0.6;
    sync.mediaTime();  // the frame loop asks the sync each frame
    EXPECT_TRUE(speech.heardAll());
    EXPECT_TRUE(speech.takeHeardAll());
    EXPECT_FALSE(speech.takeHeardAll());
    EXPECT_EQ(speech.takePromptHeard(), core::Seconds(9));
    EXPECT_FALSE(speech.takePromptHeard());
    speech.forgetPersonal();
    EXPECT_EQ(speech.said(), "");
    EXPECT_EQ(speech.utterance(), nullptr) << "its sound, once heard, goes with the customer";
    speech.start(u, track, core::Seconds(11), "", false, "saldo");  // a key's tone
    now += 0.6;
    sync.mediaTime();
    EXPECT_FALSE(speech.takePromptHeard()) << "a tone starts no timer";
    EXPECT_EQ(speech.count(), 2);
}

dialogue::SecretString typedAs(const char* text) {
    dialogue::SecretString s = dialogue::secretHolder();
    s.append(text);
    return s;
}

// Keys that cannot lead to a valid answer are greyed, and Confirmar turns green only once the
// answer is whole: the customer is never invited to send what will be refused.
TEST(Entry, OnlyKeysThatCanStillGiveAValidAnswerAndConfirmarWhenItIsWhole) {
    dialogue::InputRequest bags;  // "Quantas malas? 1 a 9"
    bags.min = 1;
    bags.max = 9;
    EXPECT_FALSE(accepts(bags, '0', typedAs(""))) << "no answer from 1 to 9 starts with 0";
    EXPECT_TRUE(accepts(bags, '5', typedAs("")));
    EXPECT_FALSE(accepts(bags, '1', typedAs("5"))) << "one place";
    EXPECT_FALSE(complete(bags, typedAs("")));
    EXPECT_TRUE(complete(bags, typedAs("5")));
    dialogue::InputRequest amount;  // R$ 10 to 250
    amount.min = 10;
    amount.max = 250;
    EXPECT_TRUE(accepts(amount, '3', typedAs(""))) << "30 to 39 are in";
    EXPECT_TRUE(accepts(amount, '0', typedAs("25")));
    EXPECT_FALSE(accepts(amount, '1', typedAs("25"))) << "251 is over";
    EXPECT_FALSE(accepts(amount, '0', typedAs("26")));
    EXPECT_FALSE(complete(amount, typedAs("3"))) << "3 is under 10";
    EXPECT_TRUE(complete(amount, typedAs("30")));
    dialogue::InputRequest account;  // six digits
    account.length = 6;
    EXPECT_TRUE(accepts(account, '0', typedAs("")));
    EXPECT_FALSE(complete(account, typedAs("12345")));
    EXPECT_TRUE(complete(account, typedAs("123456")));
    EXPECT_FALSE(accepts(account, '7', typedAs("123456")));
}

// Issue 45, point 5: money typed as on a card machine, the cents from the right, the keys that
// would pass the maximum refused.
TEST(Entry, MoneyIsTypedInCentavosFromTheRightWithinItsBounds) {
    dialogue::InputRequest topUp;  // R$ 4,40 to R$ 200,00
    topUp.kind = dialogue::InputKind::Money;
    topUp.min = 440;
    topUp.max = 20000;
    EXPECT_EQ(entryText(topUp, typedAs("")).typed, "R$\u00a00,00");
    EXPECT_EQ(entryText(topUp, typedAs("3")).typed, "R$\u00a00,03");
    EXPECT_EQ(entryText(topUp, typedAs("3000")).typed, "R$\u00a030,00");
    EXPECT_TRUE(accepts(topUp, '0', typedAs("2000"))) << "R$ 200,00, the maximum";
    EXPECT_FALSE(accepts(topUp, '1', typedAs("2000"))) << "R$ 200,01 is over the maximum";
    EXPECT_FALSE(accepts(topUp, '0', typedAs("3000"))) << "R$ 300,00 is over it too";
    EXPECT_FALSE(accepts(topUp, '0', typedAs("20000"))) << "five places at most";
    EXPECT_FALSE(complete(topUp, typedAs("400"))) << "R$ 4,00 is under R$ 4,40";
    EXPECT_TRUE(complete(topUp, typedAs("440")));
    dialogue::InputRequest large;
    large.kind = dialogue::InputKind::Money;
    EXPECT_EQ(entryText(large, typedAs("123456789")).typed, "R$\u00a01.234.567,89");
}

}  // namespace
}  // namespace rosto::kiosk
