// rosto kiosk: the attendant on the screen, running a dialogue script.

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "data_paths.hpp"
#include "presenter_cache.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/script.hpp"
#include "rosto/dialogue/secret.hpp"
#include "rosto/host/http_host.hpp"
#include "rosto/kiosk/kiosk.hpp"
#include "rosto/kiosk/kiosk_config.hpp"
#include "rosto/presenter/presenter.hpp"
#include "rosto/service/systemd.hpp"
#include "rosto/service/watchdog.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::cli {

namespace {

struct KioskCommandOptions {
    std::string script;
    std::string config;
    std::string base;
    std::string windowed;
    double runForS = 0;
    kiosk::KioskOptions kiosk;
    std::string screenshot;
    std::string screenshots;
    std::string record;
    std::string headLog;
    std::string tables;
    bool allowCustomerRecording = false;
    bool printLayout = false;
    bool printConfig = false;
    std::string hostFlag;                       // --host
    bool scriptFlag = false, baseFlag = false;  // given on the command line
    host::HostConfig host;  // effective; url empty: the script's demo data answers its calls
};

// Nothing a customer typed may leave the process: no core dump, and whatever is written
// (recordings, screenshots) readable by the kiosk's own user alone.
void keepCustomersInputInside(const core::WarningSink& warn) {
    if (!service::forbidCoreDumps()) {
        warn(
            "kiosk: core dumps could not be turned off; a crash may leave customers' input "
            "on disk (set LimitCORE=0)");
    }
    if (!dialogue::secret_memory::locked()) {
        warn(
            "kiosk: the memory for customers' input could not be locked against swap (raise "
            "LimitMEMLOCK, or run without swap)");
    }
    ::umask(0077);
}

// The operator's kiosk.conf, always: --config's, else the terminal's (/etc/rosto, or the data
// folder's). The command line is laid over it by effectiveSettings.
kiosk::KioskConfig operatorConfig(const KioskCommandOptions& o) {
    const std::filesystem::path file =
        o.config.empty() ? operatorFile(kKioskConfigRelativePath) : std::filesystem::path(o.config);
    return kiosk::parseKioskConfig(core::text::decodeTextFile(core::readFile(file), file.string()),
                                   file);
}

// The terminal's name in its calls: kiosk.conf's, else the machine's.
std::string terminalName(const std::string& configured) {
    if (!configured.empty()) {
        return configured;
    }
    char name[256] = {};
    return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : "rosto";
}

// The host as kiosk.conf and --host say: --host replaces the URL; what the terminal trusts
// (the CA, its certificate, the proxy) is kiosk.conf's alone.
host::HostConfig hostConfigFrom(const kiosk::KioskConfig& config, const std::string& hostFlag) {
    host::HostConfig h;
    h.url = hostFlag.empty() ? config.host : hostFlag;
    h.caFile = config.hostCa;
    h.systemCa = config.hostSystemCa;
    h.proxy = config.hostProxy;
    h.certFile = config.hostCert;
    h.keyFile = config.hostKey;
    h.terminal = terminalName(config.terminalId);
    return h;
}

// One pass: kiosk.conf, then the command line on top.
void effectiveSettings(KioskCommandOptions& o, const kiosk::KioskConfig& config) {
    if (o.script.empty()) {
        o.script = config.script.string();
    }
    if (o.base.empty()) {
        o.base = config.presenter;
    }
    o.kiosk.volumeLevel = config.volumeLevel;
    o.kiosk.screenInches = config.screenInches;
    o.kiosk.spokenNavigation = config.spokenNavigation;
    o.kiosk.keyClick = config.keyClick;
    o.kiosk.headMotion = config.headMotion;
    o.kiosk.expressions = config.expressions;
    o.kiosk.metricsFile = config.metricsFile;
    o.host = hostConfigFrom(config, o.hostFlag);
}

// Where a setting came from: a flag, kiosk.conf's line, or the default.
std::string originOf(const kiosk::KioskConfig& config, const std::string& key,
                     const std::string& flag = "") {
    if (!flag.empty()) {
        return flag;
    }
    const auto line = config.lineOf.find(key);
    return line == config.lineOf.end() ? "default"
                                       : config.file.string() + ":" + std::to_string(line->second);
}

// rosto kiosk --print-config: the settings the kiosk would run with, and where each came from.
void printConfig(const KioskCommandOptions& o, const kiosk::KioskConfig& config,
                 std::ostream& out) {
    const auto row = [&](const std::string& key, const std::string& value,
                         const std::string& origin) {
        out << key << '\t' << (value.empty() ? "-" : value) << '\t' << origin << '\n';
    };
    const auto path = [](const std::filesystem::path& p) { return p.string(); };
    row("script", o.script, originOf(config, "script", o.scriptFlag ? "--script" : ""));
    row("presenter", o.base.empty() ? "default" : o.base,
        originOf(config, "presenter", o.baseFlag ? "--base" : ""));
    row("volume",
        std::to_string(o.kiosk.volumeLevel > 0 ? o.kiosk.volumeLevel : kiosk::kDefaultVolumeLevel),
        originOf(config, "volume"));
    char inches[32] = "";
    if (o.kiosk.screenInches > 0) {
        std::snprintf(inches, sizeof inches, "%g", o.kiosk.screenInches);
    }
    row("screen_inches", inches, originOf(config, "screen_inches"));
    row("spoken_navigation", o.kiosk.spokenNavigation ? "on" : "off",
        originOf(config, "spoken_navigation"));
    row("key_click", o.kiosk.keyClick ? "on" : "off", originOf(config, "key_click"));
    row("head_motion", o.kiosk.headMotion ? "on" : "off", originOf(config, "head_motion"));
    row("expressions", o.kiosk.expressions ? "on" : "off", originOf(config, "expressions"));
    row("host", o.host.url, originOf(config, "host", o.hostFlag.empty() ? "" : "--host"));
    row("host_ca", o.host.systemCa ? "system" : path(o.host.caFile), originOf(config, "host_ca"));
    row("host_cert", path(o.host.certFile), originOf(config, "host_cert"));
    row("host_key", path(o.host.keyFile), originOf(config, "host_key"));
    row("host_proxy", o.host.proxy, originOf(config, "host_proxy"));
    row("terminal_id", o.host.terminal,
        config.terminalId.empty() ? "the machine's host name" : originOf(config, "terminal_id"));
    row("metrics_file", path(o.kiosk.metricsFile), originOf(config, "metrics_file"));
}

// Recordings and screenshots: only where allowed, never over what the user has.
void checkOutputs(KioskCommandOptions& o) {
    if ((!o.record.empty() || !o.screenshots.empty() || !o.screenshot.empty()) && !o.kiosk.demo &&
        !o.allowCustomerRecording) {
        throw core::InputError(
            "kiosk: --record, --screenshot and --screenshots keep what real customers saw "
            "and heard; they are for --demo, or give --allow-customer-recording to record "
            "real sessions knowingly");
    }
    if (!o.screenshot.empty()) {
        checkCanWrite(o.screenshot, true);  // a screenshot is made again and again
        o.kiosk.screenshot = o.screenshot;
    }
    if (!o.record.empty()) {
        checkCanWrite(o.record, false);  // a recording is never overwritten
        o.kiosk.record = o.record;
    }
    if (!o.headLog.empty()) {
        checkCanWrite(o.headLog, false);
        o.kiosk.headLog = o.headLog;
    }
    if (!o.screenshots.empty()) {
        std::error_code ec;
        if (std::filesystem::exists(o.screenshots, ec) &&
            !std::filesystem::is_directory(o.screenshots, ec)) {
            throw core::InputError(o.screenshots, 0, "is a file, expected a folder");
        }
        o.kiosk.screenshotDir = o.screenshots;
    }
}

// A customer's terminal is full screen and locked; a window, or the demo, is a developer's or
// a showroom's.
ui::Display::Options displayOptions(const KioskCommandOptions& o) {
    ui::Display::Options d;
    if (!o.windowed.empty()) {
        std::tie(d.width, d.height) = parseVideoSize(o.windowed);
    }
    d.lockedDown = !o.kiosk.demo && o.windowed.empty();
    return d;
}

// Under systemd: ready once the first frame is on the screen, a watchdog ping from the loop,
// and a clean stop on SIGTERM. One-line records on stderr, for the journal.
void serveUnderSystemd(kiosk::KioskDependencies& inputs,
                       std::optional<service::WatchdogPinger>& watchdog, const Io& io,
                       core::Seconds startedAt) {
    inputs.log = [&io](const std::string& line) {
        io.err << "rosto: kiosk: " << core::text::oneLine(line, 1000) << std::endl;
    };
    if (const auto interval = service::systemdWatchdogInterval()) {
        watchdog.emplace(*interval, core::steadySeconds,
                         [] { service::notifySystemd("WATCHDOG=1"); });
        inputs.log("systemd watchdog: a ping every " +
                   core::text::formatMs(core::Millis(watchdog->period()).count()) + " ms");
    }
    inputs.heartbeat = [&watchdog, log = inputs.log, startedAt, ready = false]() mutable {
        if (!ready) {
            service::notifySystemd("READY=1");
            ready = true;
            log("first frame on the screen " +
                std::to_string(
                    std::lround(core::Millis(core::steadySeconds() - startedAt).count())) +
                " ms after start");
        }
        if (watchdog) {
            watchdog->alive();
        }
    };
    service::stopOnTerminationSignals();
    inputs.stopRequested = [] { return service::stopRequested(); };
}

// The terminal's host, when kiosk.conf or --host names one (else the script's demo data). The
// host library names its fields; the operator knows them as kiosk.conf's keys and the flag.
std::unique_ptr<dialogue::Host> hostFor(const KioskCommandOptions& o,
                                        const kiosk::KioskConfig& config,
                                        const core::WarningSink& warn) {
    if (o.host.url.empty()) {
        return nullptr;
    }
    try {
        auto host = host::makeHttpHost(o.host, warn);
        warn("kiosk: calls go to " + o.host.url + " as terminal " + o.host.terminal);
        return host;
    } catch (const host::ConfigError& e) {
        if (e.field() == "url" && !o.hostFlag.empty()) {
            throw core::InputError("kiosk: --host: " + e.why());
        }
        static const std::map<std::string, std::string> keyOf = {
            {"url", "host"},           {"caFile", "host_ca"},
            {"certFile", "host_cert"}, {"keyFile", "host_key"},
            {"proxy", "host_proxy"},   {"certFile and keyFile", "host_cert and host_key"}};
        const auto key = keyOf.find(e.field());
        const std::string name = key == keyOf.end() ? e.field() : key->second;
        const auto line = config.lineOf.find(name);
        throw core::InputError(config.file, line == config.lineOf.end() ? 0 : line->second,
                               name + ": " + e.why());
    }
}

// The service's logo; one that cannot be read is left out: the terminal still serves.
std::optional<synth::RgbaImage> logoOf(const dialogue::Script& script,
                                       const core::WarningSink& warn) {
    if (script.look.logo.empty()) {
        return std::nullopt;
    }
    try {
        synth::RgbaImage logo = ui::loadPhoto(script.look.logo).image;
        if (logo.width > dialogue::kMaxLogoPixels || logo.height > dialogue::kMaxLogoPixels) {
            // changed since the script was checked: never held at full size
            throw core::InputError(script.look.logo, 0,
                                   "is " + std::to_string(logo.width) + "×" +
                                       std::to_string(logo.height) + " pixels, more than " +
                                       std::to_string(dialogue::kMaxLogoPixels) + " a side");
        }
        return logo;
    } catch (const core::InputError& e) {
        warn(std::string("kiosk: the logo is left out: ") + e.what());
        return std::nullopt;
    }
}

void runKioskCommand(KioskCommandOptions& o, const Io& io) {
    const core::Seconds startedAt = core::steadySeconds();
    o.kiosk.runFor = core::Seconds(o.runForS);
    const core::WarningSink warn = core::warningsTo(io.err);
    if (o.printLayout && o.windowed.empty()) {
        throw core::InputError("kiosk: --print-layout needs the screen's size: --windowed WxH");
    }
    if (!o.printLayout && !o.printConfig) {
        keepCustomersInputInside(warn);
        checkOutputs(o);
    }
    o.scriptFlag = !o.script.empty();
    o.baseFlag = !o.base.empty();
    const kiosk::KioskConfig config = operatorConfig(o);
    effectiveSettings(o, config);
    if (o.printConfig) {
        printConfig(o, config, io.out);
        return;
    }
    const auto script = loadScriptReporting(o.script, io.err);
    if (!script) {
        throw core::InputError(o.script + ": the script has errors; the kiosk does not start");
    }
    const dialogue::Wording wording =
        dialogue::loadWording(operatorFile(kWordingRelativePath),
                              requireConfigDir() / kWordingRelativePath, core::warningsTo(io.err));
    const synth::PhoneticTables tables = loadTables(o.tables);
    kiosk::KioskDependencies inputs;
    const std::string baseDir =
        o.base.empty() && script->presenter != "default" ? script->presenter : o.base;
    const synth::ImageBase base = loadBase(baseDir, tables);
    if (o.printLayout) {
        const auto [width, height] = parseVideoSize(o.windowed);
        kiosk::printLayout(*script, wording, base,
                           kiosk::screenOf(width, height, o.kiosk.screenInches), io.out);
        return;
    }
    if (baseDir.empty()) {  // the built-in presenter: drawn again at the size shown
        inputs.drawBaseAt = [&tables, &base, warn](double scale) {
            const presenter::PresenterSize design;  // the size `base` was drawn at
            const double shown = scale * base.face.width / design.faceWidth();
            return cachedPresenter(
                presenterCacheDir(), requireConfigDir(), shown, tables,
                [&tables](double s) {
                    const auto postures =
                        presenter::loadPostures(requireConfigDir() / kPosturesRelativePath, tables);
                    return presenter::makePresenter(tables, postures, presenter::PresenterSize{s});
                },
                warn);
        };
    }
    const std::optional<synth::RgbaImage> logo = logoOf(*script, warn);
    inputs.logo = logo ? &*logo : nullptr;
    inputs.script = &*script;
    inputs.wording = &wording;
    inputs.base = &base;
    inputs.tables = &tables;
    inputs.warn = warn;
    const synth::PresenterVoice voice = base.voice;
    const double rate = script->voiceRate;
    inputs.makeSpeech = [&io, voice, rate](bool slow) {
        // lip-reading mode: 30 % slower, so that each mouth shape is held longer
        return std::make_unique<espeak::EspeakSpeech>(
            makeSpeech(io, voice, rate * (slow ? 0.7 : 1.0)));
    };
    ui::Display display(displayOptions(o));
    // the stream opens ahead of the first sentence, at the speech's rate
    audio_output::PortAudioPlayer player(warn);
    player.prepare(inputs.sampleRate);
    inputs.display = &display;
    inputs.audio = &player;
    const std::unique_ptr<dialogue::Host> host = hostFor(o, config, warn);
    inputs.host = host.get();
    std::optional<service::WatchdogPinger> watchdog;
    serveUnderSystemd(inputs, watchdog, io, startedAt);
    kiosk::runKiosk(inputs, o.kiosk, io.out);
    service::notifySystemd("STOPPING=1");
}

}  // namespace

void addKioskCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<KioskCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "kiosk", "the attendant on the screen, running a dialogue script (full screen)");
    command->footer(
        "Keys: 0-9 choose (the key on the button) or type, A-Z type a code, F1-F8 the side "
        "keys (the option in their row), Enter confirms, Backspace corrects, Escape cancels "
        "back to the start; * or R repeats, + and - set the volume, # or L toggles "
        "lip-reading mode. Without a display: SDL_VIDEODRIVER=offscreen or xvfb-run.");
    command
        ->add_option("--script", o->script,
                     "the dialogue script (default: the one kiosk.conf names)")
        ->type_name("FILE");
    command
        ->add_option("--config", o->config,
                     "the operator's kiosk.conf (default: /etc/rosto/kiosk.conf on an installed "
                     "terminal)")
        ->type_name("FILE");
    command->add_option("--base", o->base, "image base folder (default: the built-in presenter)")
        ->type_name("DIR");
    command->add_option("--windowed", o->windowed, "a window of this size instead of full screen")
        ->type_name("WxH")
        ->check(videoSize());
    command->add_flag("--demo", o->kiosk.demo,
                      "play the script by itself, choosing options and typing fictional input");
    command->add_option("--run-for", o->runForS, "stop after this many seconds")
        ->type_name("S")
        ->check(decimalBetween(0, 7 * 24 * 3600, "seconds, more than 0"));
    command->add_option("--screenshot", o->screenshot, "save the last frame as a PNG")
        ->type_name("FILE.png");
    command
        ->add_option("--passes", o->kiosk.passes,
                     "with --demo: stop after this many customers (one pass of the script each)")
        ->type_name("N")
        ->check(CLI::Range(1, 100000));
    command
        ->add_option("--screenshots", o->screenshots,
                     "save a PNG of each screen, mid-sentence, into this folder")
        ->type_name("DIR");
    command->add_option("--record", o->record, "write what the screen shows, with the sound")
        ->type_name("FILE.mp4");
    command->add_flag("--allow-customer-recording", o->allowCustomerRecording,
                      "allow --record, --screenshot and --screenshots outside --demo: they keep "
                      "what real customers saw and heard (files readable by their owner only)");
    command
        ->add_option("--head-log", o->headLog,
                     "write each frame's head pose and gaze and each utterance's phrase ends "
                     "(tab-separated), to measure the head's and the eyes' motion")
        ->type_name("FILE.tsv");
    command->add_flag("--stats", o->kiosk.stats,
                      "print frame times, late frames, memory and speech latency at the end");
    command->add_option("--hour", o->kiosk.hour, "the hour of the day, 0-23, for the greeting")
        ->check(CLI::Range(0, 23));
    command->add_flag("--print-config", o->printConfig,
                      "print the settings the kiosk would run with (tab-separated: key, value, "
                      "where it came from: kiosk.conf's line, a flag or the default), and stop");
    command->add_flag("--print-layout", o->printLayout,
                      "print where each element of each screen is (node, element, label, x, y, "
                      "w, h; tab-separated) for the --windowed size, and stop");
    command
        ->add_option("--host", o->hostFlag,
                     "the terminal's host for the script's calls: http://127.0.0.1:PORT, "
                     "unix:/path or https://… (default: kiosk.conf's host, else the script's demo "
                     "data)")
        ->type_name("URL");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] { runKioskCommand(*o, io); });
}

}  // namespace rosto::cli
