// rosto kiosk on SDL's offscreen driver and ALSA's null device: the whole loop, looked at
// through its screenshot and its figures.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "rosto/presenter/drawing.hpp"
#include "rosto/synth/png_io.hpp"
#include "support/cli_run.hpp"
#include "support/paced_audio.hpp"
#include "support/quiet_audio.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;

const std::string kBanco = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/banco.yaml";

// `rosto kiosk ARGS` on SDL's offscreen driver, or its dummy one where offscreen cannot open a
// window (offscreen needs EGL).
test::CliResult runKiosk(const std::vector<std::string>& args) {
    test::CliResult r{};
    for (const char* driver : {"offscreen", "dummy"}) {
        ::setenv("SDL_VIDEODRIVER", driver, 1);
        r = run(args);
        if (r.status != 1 || r.err.find("no display") == std::string::npos) {
            break;
        }
    }
    return r;
}

TEST(Kiosk, RefusesAnInvalidScriptWithItsMessages) {
    test::TempDir dir;
    const auto file = dir.path() / "ruim.yaml";
    std::ofstream(file) << "start: nada\nnodes: {}\n";
    const auto r = run({"kiosk", "--script", file.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr(":1:8: error: start: no node named 'nada'"));
    EXPECT_THAT(r.err, HasSubstr("the kiosk does not start"));
}

TEST(Kiosk, WithoutADisplaySaysHowToRunIt) {
    ::setenv("SDL_VIDEODRIVER", "no-such-driver", 1);
    const auto r = run({"kiosk", "--script", kBanco, "--run-for", "1"});
    EXPECT_EQ(r.status, 1);
    EXPECT_THAT(r.err, HasSubstr("no display"));
    EXPECT_THAT(r.err, HasSubstr("SDL_VIDEODRIVER=offscreen"));
    EXPECT_THAT(r.err, HasSubstr("xvfb-run"));
}

TEST(Kiosk, DemoModePlaysTheScriptByItself) {
    test::TempDir dir;
    test::useAlsaNullDevice(dir);
    const auto shot = dir.path() / "kiosk.png";
    const auto r =
        runKiosk({"kiosk", "--script", kBanco, "--windowed", "1024x768", "--demo", "--run-for", "8",
                  "--screenshot", shot.string(), "--stats", "--hour", "10"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m,
                                  std::regex(R"(kiosk stats: frames=(\d+) .* utterances=(\d+) )")))
        << r.out;
    EXPECT_GT(std::stoi(m[1]), 200) << "about 60 frames a second for 8 s";
    EXPECT_GE(std::stoi(m[2]), 2) << "the greeting and at least one answer";
    const synth::RgbaImage image = synth::readPngRgba(shot);
    ASSERT_EQ(image.width, 1024);
    ASSERT_EQ(image.height, 768);
    // the face at the left of the panel, in the middle of its room: skin, not the backdrop
    const uint8_t* p = image.at(250, 250);
    EXPECT_GT(p[0], p[2] + 40) << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
}

// Without --script the operator's kiosk.conf says what to run (on a terminal /etc/rosto's);
// its mistakes stop the kiosk before it opens the screen.
TEST(Kiosk, TheOperatorsConfigChoosesTheScriptAndItsMistakesAreNamed) {
    test::TempDir dir;
    test::useAlsaNullDevice(dir);
    std::filesystem::copy_file(kBanco, dir.path() / "meu.yaml");
    std::filesystem::copy(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/data",
                          dir.path() / "data");
    std::filesystem::copy(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/logos",
                          dir.path() / "logos");
    const auto conf = dir.path() / "kiosk.conf";
    std::ofstream(conf) << "; o do caixa 3\nscript meu.yaml\nvolume 2\n";
    const auto r =
        runKiosk({"kiosk", "--config", conf.string(), "--windowed", "640x480", "--run-for", "1"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr("rosto: kiosk: started: script " +
                                 (dir.path() / "meu.yaml").string() + ", screen 640x480"));
    EXPECT_THAT(r.err, HasSubstr("rosto: kiosk: stopped after "));

    std::ofstream(conf) << "script meu.yaml\nvolume 11\n";
    const auto bad = run({"kiosk", "--config", conf.string()});
    EXPECT_EQ(bad.status, 2);
    EXPECT_THAT(bad.err, HasSubstr(conf.string() + ":2: volume: expected a whole number from 1 "
                                                   "to 8, found '11'"));
}

// kiosk.conf is read whatever the command line gives (--script used to skip it, and with it
// the host, the volume and the metrics), the flags laid over it; --print-config says where each
// setting came from.
TEST(Kiosk, TheOperatorsConfigIsAlwaysReadAndTheFlagsLieOverIt) {
    test::TempDir dir;
    const auto conf = dir.path() / "kiosk.conf";
    std::ofstream(conf) << "script " << kBanco << "\nvolume 3\nhost http://127.0.0.1:8089\n"
                        << "metrics_file figuras.prom\n";
    const auto r =
        run({"kiosk", "--config", conf.string(), "--script", "outro.yaml", "--print-config"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("script\toutro.yaml\t--script\n"));
    EXPECT_THAT(r.out, HasSubstr("volume\t3\t" + conf.string() + ":2\n"));
    EXPECT_THAT(r.out, HasSubstr("host\thttp://127.0.0.1:8089\t" + conf.string() + ":3\n"));
    EXPECT_THAT(r.out, HasSubstr("metrics_file\t" + (dir.path() / "figuras.prom").string()));
    EXPECT_THAT(r.out, HasSubstr("key_click\toff\tdefault\n"));
    const auto flag =
        run({"kiosk", "--config", conf.string(), "--host", "unix:/run/t.sock", "--print-config"});
    EXPECT_THAT(flag.out, HasSubstr("host\tunix:/run/t.sock\t--host\n"));
    // without --config: the terminal's kiosk.conf (here the data folder's), not nothing
    const auto shipped = run({"kiosk", "--script", kBanco, "--print-config"});
    EXPECT_THAT(shipped.out, testing::ContainsRegex("volume\t6\t[^\t]*kiosk.conf:[0-9]+\n"));
}

// Issue 47: the head moves and the face takes the screen's mood unless kiosk.conf says off.
TEST(Kiosk, HeadMotionAndExpressionsAreOnUnlessTheConfigTurnsThemOff) {
    test::TempDir dir;
    const auto conf = dir.path() / "kiosk.conf";
    std::ofstream(conf) << "script " << kBanco << "\n";
    EXPECT_THAT(run({"kiosk", "--config", conf.string(), "--print-config"}).out,
                HasSubstr("head_motion\ton\tdefault\n"));
    std::ofstream(conf) << "script " << kBanco << "\nhead_motion off\n";
    EXPECT_THAT(run({"kiosk", "--config", conf.string(), "--print-config"}).out,
                HasSubstr("head_motion\toff\t" + conf.string() + ":2\n"));
    std::ofstream(conf) << "script " << kBanco << "\nhead_motion sim\n";
    const auto bad = run({"kiosk", "--config", conf.string(), "--print-config"});
    EXPECT_EQ(bad.status, 2);
    EXPECT_THAT(bad.err,
                HasSubstr(conf.string() + ":2: head_motion: expected on or off, found 'sim'"));
}

TEST(Kiosk, AHostSettingThatCannotWorkIsNamedAsTheOperatorWroteIt) {
    test::TempDir dir;
    const auto conf = dir.path() / "kiosk.conf";
    std::ofstream(conf) << "script " << kBanco << "\nhost https://banco.exemplo:8443\n"
                        << "host_ca nao-existe.pem\n";
    const auto r = run({"kiosk", "--config", conf.string(), "--windowed", "640x480"});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr(conf.string() + ":3: host_ca: cannot read"));
    const auto flag =
        run({"kiosk", "--config", conf.string(), "--host", "ftp://x", "--windowed", "640x480"});
    EXPECT_THAT(flag.err, HasSubstr("kiosk: --host: expected an https:// URL"));
}

// --record: the session as an MP4 (picture and sound), never over a file that is there;
// --screenshots: a PNG of each screen, named by its order and node.
TEST(Kiosk, RecordsTheSessionAndAScreenshotOfEachScreenAndNeverOverwrites) {
    test::TempDir dir;
    // no sound card: the speech runs on the wall clock, as long as it really lasts (ALSA's null
    // device takes samples faster than real time)
    test::useNoSoundCard(dir);
    const auto mp4 = dir.path() / "sessao.mp4";
    const auto screens = dir.path() / "telas";
    const std::vector<std::string> args = {
        "kiosk", "--script", kBanco,       "--windowed",    "640x480",        "--demo", "--run-for",
        "6",     "--record", mp4.string(), "--screenshots", screens.string(), "--hour", "10"};
    const auto r = runKiosk(args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("recorded " + mp4.string() + ": 15"));  // 25 fps, 6 s
    ASSERT_TRUE(std::filesystem::exists(mp4));
    EXPECT_GT(std::filesystem::file_size(mp4), 20000u);
    EXPECT_TRUE(std::filesystem::exists(screens / "01-inicio.png"));
    // readable by the kiosk's own user alone, whatever the umask
    using std::filesystem::perms;
    const perms others = perms::group_all | perms::others_all;
    EXPECT_EQ(std::filesystem::status(mp4).permissions() & others, perms::none);
    EXPECT_EQ(std::filesystem::status(screens / "01-inicio.png").permissions() & others,
              perms::none);
    EXPECT_EQ(std::filesystem::status(screens).permissions() & others, perms::none);
    const auto size = std::filesystem::file_size(mp4);
    const auto again = runKiosk(args);
    EXPECT_EQ(again.status, 2);
    EXPECT_THAT(again.err, HasSubstr("sessao.mp4"));
    EXPECT_EQ(std::filesystem::file_size(mp4), size) << "the first recording is kept";
}

// A real session's picture and sound are the customers': not recorded unless the operator says
// so knowingly.
TEST(Kiosk, RecordsRealCustomersOnlyWhenAllowed) {
    test::TempDir dir;
    test::useNoSoundCard(dir);
    const auto mp4 = dir.path() / "real.mp4";
    for (const char* what : {"--record", "--screenshots", "--screenshot"}) {
        const std::string file = (dir.path() / (std::string(what + 2) + ".out")).string();
        const auto r = run({"kiosk", "--script", kBanco, "--run-for", "1", what, file});
        EXPECT_EQ(r.status, 2) << what;
        EXPECT_THAT(r.err, HasSubstr("--allow-customer-recording")) << what;
        EXPECT_FALSE(std::filesystem::exists(file)) << what;
    }
    const auto r = runKiosk({"kiosk", "--script", kBanco, "--windowed", "320x240", "--run-for", "1",
                             "--record", mp4.string(), "--allow-customer-recording"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(mp4));
}

// One customer's whole pass of a shipped script by the demo, on the paced sound device (a
// PulseAudio null sink, as a terminal plays): every utterance is heard to its end on the audio
// clock and the session goes round to the welcome screen. On this device the kiosk once stopped
// after its first sentence.
class PacedKiosk : public ::testing::TestWithParam<std::string> {};

double statsFigure(const std::string& out, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(out, m, std::regex(" " + name + "=([0-9.]+)"))) {
        ADD_FAILURE() << "no " << name << " in: " << out;
        return -1;
    }
    return std::stod(m[1]);
}

TEST_P(PacedKiosk, TheDemoCustomerIsServedToTheEndOnTheAudioClock) {
    test::TempDir dir;
    ROSTO_PACED_DEVICE(sink, dir);
    ::setenv("SDL_VIDEODRIVER", "dummy", 1);  // software drawing: the device sets the pace
    const std::string script = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/" + GetParam();
    const auto r = run({"kiosk", "--script", script, "--windowed", "1024x768", "--demo", "--passes",
                        "1", "--run-for", "400", "--stats", "--hour", "10"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::cout << r.out;  // the figures on the audio clock, for whoever reads the test's log
    EXPECT_DOUBLE_EQ(statsFigure(r.out, "passes"), 1) << "the session did not go round";
    EXPECT_GE(statsFigure(r.out, "utterances"), 4);
    EXPECT_DOUBLE_EQ(statsFigure(r.out, "wall_clock_utterances"), 0)
        << "an utterance was not heard on the device: " << r.err;
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("audio:"))) << "the player warned";
    // every utterance started was heard to its end and logged
    const std::regex heardLine(R"(utterance \d+ at node)");
    const std::ptrdiff_t heard = std::distance(
        std::sregex_iterator(r.err.begin(), r.err.end(), heardLine), std::sregex_iterator());
    EXPECT_EQ(heard, static_cast<std::ptrdiff_t>(statsFigure(r.out, "utterances")));
    EXPECT_LE(statsFigure(r.out, "av_p99_ms"), 45) << "ATSC IS-191: audio at most 45 ms late";
}

INSTANTIATE_TEST_SUITE_P(ShippedScripts, PacedKiosk,
                         ::testing::Values("banco.yaml", "aeroporto.yaml", "clinica.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& script) {
                             return script.param.substr(0, script.param.find('.'));
                         });

}  // namespace
}  // namespace rosto::cli

namespace rosto::cli {
namespace {

struct PrintedRect {
    int x, y, w, h;
};

struct Element {
    std::string node, element, label;
    PrintedRect rect;
};

std::vector<Element> printedLayout(const std::string& script, const std::string& size,
                                   std::string* err = nullptr) {
    const auto r = run({"kiosk", "--script", script, "--windowed", size, "--print-layout"});
    EXPECT_EQ(r.status, 0) << r.err;
    if (err != nullptr) {
        *err = r.err;
    }
    std::vector<Element> out;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
        std::vector<std::string> fields;
        std::istringstream split(line);
        for (std::string f; std::getline(split, f, '\t');) {
            fields.push_back(f);
        }
        EXPECT_EQ(fields.size(), 7u) << line;
        if (fields.size() == 7) {
            out.push_back({fields[0],
                           fields[1],
                           fields[2],
                           {std::stoi(fields[3]), std::stoi(fields[4]), std::stoi(fields[5]),
                            std::stoi(fields[6])}});
        }
    }
    return out;
}

// What integrators design the bezel around, and what the customer tests touch: every screen of
// every node, the face in one place throughout, keys a finger can hit.
TEST(Kiosk, PrintsTheLayoutOfEveryScreenWithoutOpeningAWindow) {
    const double keyMm = 12;
    const double gapMm = 2;
    const double pxPerMm = 96 / 25.4;  // no screen size given: the 96-dpi reference
    for (const std::string name : {"banco", "aeroporto", "clinica"}) {
        const std::string script =
            std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/" + name + ".yaml";
        for (const std::string size : {"1080x1920", "1920x1080", "1024x768", "1280x1024"}) {
            ::setenv("SDL_VIDEODRIVER", "no-such-driver", 1);  // no window is opened
            const auto elements = printedLayout(script, size);
            ::unsetenv("SDL_VIDEODRIVER");
            ASSERT_FALSE(elements.empty()) << name << " " << size;
            std::set<std::string> nodes;
            const Element* face = nullptr;
            std::map<std::string, std::vector<PrintedRect>> keys;
            for (const auto& e : elements) {
                nodes.insert(e.node);
                EXPECT_TRUE(
                    std::set<std::string>({"face", "caption", "entry", "option", "key", "utility"})
                        .count(e.element))
                    << e.element;
                if (e.element == "face") {
                    if (face == nullptr) {
                        face = &e;
                    }
                    EXPECT_EQ(e.rect.x, face->rect.x) << name << " " << size << " " << e.node;
                    EXPECT_EQ(e.rect.y, face->rect.y) << name << " " << size << " " << e.node;
                    EXPECT_EQ(e.rect.w, face->rect.w) << name << " " << size << " " << e.node;
                    EXPECT_EQ(e.rect.h, face->rect.h) << name << " " << size << " " << e.node;
                }
                if (e.element == "key") {
                    EXPECT_GE(e.rect.w, keyMm * pxPerMm) << e.node << " " << e.label;
                    EXPECT_GE(e.rect.h, keyMm * pxPerMm) << e.node << " " << e.label;
                    keys[e.node].push_back(e.rect);
                }
            }
            for (const auto& [node, rects] : keys) {
                for (size_t i = 0; i < rects.size(); ++i) {
                    for (size_t j = i + 1; j < rects.size(); ++j) {
                        const auto& a = rects[i];
                        const auto& b = rects[j];
                        const int apart = std::max(std::max(b.x - (a.x + a.w), a.x - (b.x + b.w)),
                                                   std::max(b.y - (a.y + a.h), a.y - (b.y + b.h)));
                        EXPECT_GE(apart, gapMm * pxPerMm) << node << " keys " << i << ", " << j;
                    }
                }
            }
            EXPECT_TRUE(nodes.count("welcome"));
            EXPECT_TRUE(nodes.count("mais_tempo"));
        }
    }
    // the keypad where banco asks for the account, with its command keys; the keyboard where
    // aeroporto asks for the booking code
    const auto banco = printedLayout(kBanco, "1920x1080");
    std::set<std::string> atAccount;
    for (const auto& e : banco) {
        if (e.node == "conta_saldo") {
            atAccount.insert(e.element + ":" + e.label);
        }
    }
    for (const char* k : {"key:1", "key:0", "key:Corrigir", "key:Cancelar", "key:Confirmar",
                          "entry:", "face:", "caption:", "utility:Repetir"}) {
        EXPECT_TRUE(atAccount.count(k)) << k;
    }
    EXPECT_FALSE(atAccount.count("key:Q")) << "a number is typed on the keypad";
    bool keyboard = false;
    for (const auto& e : printedLayout(
             std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/aeroporto.yaml", "1080x1920")) {
        keyboard = keyboard || (e.node == "localizador" && e.element == "key" && e.label == "Q");
    }
    EXPECT_TRUE(keyboard) << "the booking code on the keyboard";
    const auto r = run({"kiosk", "--script", kBanco, "--print-layout"});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("--print-layout needs the screen's size"));
}

}  // namespace
}  // namespace rosto::cli

namespace rosto::cli {
namespace {

// A kiosk restarted by its watchdog shows the attendant at once: the presenter drawn for a
// portrait screen (1.5× her design) is kept, found at the next start, and drawn again when the
// kept copy is damaged.
TEST(Kiosk, ThePresenterDrawnForTheScreenIsKeptForTheNextStart) {
    test::TempDir dir;
    test::useAlsaNullDevice(dir);
    const std::string before = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
    ::setenv("XDG_CACHE_HOME", (dir.path() / "cache").c_str(), 1);
    const std::vector<std::string> args = {"kiosk",     "--script",  kBanco, "--windowed",
                                           "1080x1920", "--run-for", "0.5"};
    const auto first = runKiosk(args);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_THAT(first.err, HasSubstr("first frame on the screen"));
    std::vector<std::filesystem::path> kept;
    for (const auto& e : std::filesystem::directory_iterator(dir.path() / "cache" / "rosto")) {
        kept.push_back(e.path());
    }
    ASSERT_EQ(kept.size(), 1u) << "one presenter, no partial folder left";
    EXPECT_THAT(kept[0].filename().string(), ::testing::StartsWith("presenter-"));
    // named by the drawing's code too: another build's drawing of the same version is not taken
    EXPECT_THAT(kept[0].filename().string(),
                HasSubstr(std::string("-") + presenter::kDrawingDigest + "-"));
    EXPECT_THAT(presenter::kDrawingDigest, ::testing::MatchesRegex("[0-9a-f]{16}"));
    EXPECT_TRUE(std::filesystem::exists(kept[0] / "manifest.txt"));
    const auto written = std::filesystem::last_write_time(kept[0] / "manifest.txt");

    const auto second = runKiosk(args);
    ASSERT_EQ(second.status, 0) << second.err;
    EXPECT_EQ(std::filesystem::last_write_time(kept[0] / "manifest.txt"), written)
        << "found, not drawn again";
    EXPECT_THAT(second.err, ::testing::Not(HasSubstr("presenter cache")));

    std::ofstream(kept[0] / "manifest.txt") << "not a manifest\n";
    const auto third = runKiosk(args);
    ASSERT_EQ(third.status, 0) << third.err;
    EXPECT_THAT(third.err, HasSubstr("cannot be read"));
    EXPECT_THAT(third.err, HasSubstr("drawing it again"));
    if (before.empty()) {
        ::unsetenv("XDG_CACHE_HOME");
    } else {
        ::setenv("XDG_CACHE_HOME", before.c_str(), 1);
    }
}

}  // namespace
}  // namespace rosto::cli
