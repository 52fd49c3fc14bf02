#include "cli.hpp"

#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "config_paths.hpp"
#include "rosto/synth/error.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/text.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::app {

namespace {

constexpr const char* kVersion = "0.1.0";

const char* kUsage =
    "Usage: rosto COMMAND [OPTIONS]\n"
    "\n"
    "Commands:\n"
    "  demo      the main job: what the product can do today, on its built-in sample\n"
    "  visemes   print the context-dependent viseme track of a timed transcription\n"
    "  help      show this text\n"
    "  version   print the version\n"
    "\n"
    "rosto visemes (--phones FILE | --textgrid FILE) [--explain] [--tables FILE]\n"
    "  --phones FILE    plain format: one 'PHONE DURATION_MS' per line ('-' reads stdin)\n"
    "  --textgrid FILE  Praat TextGrid; tier 'phones' or 'phone', else the first interval tier\n"
    "  --explain        add the context used: left, right and the rule that decided\n"
    "  --tables FILE    phonetic tables to use instead of config/phonetics/pt-br.visemes\n"
    "  Output: tab-separated start_ms, duration_ms, phone, viseme, image (canonical 1-34).\n"
    "\n"
    "Exit status: 0 success, 2 bad arguments or input (message names file:line), 1 other "
    "failure.\n";

// Parsed "--name value" and "--flag" options of one subcommand.
class Options {
  public:
    Options(const std::vector<std::string>& args, size_t first,
            const std::map<std::string, bool>& spec) {
        for (size_t i = first; i < args.size(); ++i) {
            std::string name = args[i];
            std::optional<std::string> value;
            if (name.rfind("--", 0) != 0) {
                throw InputError("unexpected argument '" + name + "' (see 'rosto help')");
            }
            if (const auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            const auto known = spec.find(name);
            if (known == spec.end()) {
                throw InputError("unknown option '" + name + "' (see 'rosto help')");
            }
            const bool takesValue = known->second;
            if (takesValue && !value) {
                if (i + 1 >= args.size()) {
                    throw InputError("option " + name + " needs a value");
                }
                value = args[++i];
            }
            if (!takesValue && value) {
                throw InputError("option " + name + " takes no value");
            }
            if (values_.count(name)) {
                throw InputError("option " + name + " given twice");
            }
            values_[name] = value.value_or("");
        }
    }

    bool has(const std::string& name) const { return values_.count(name) != 0; }
    std::optional<std::string> get(const std::string& name) const {
        const auto it = values_.find(name);
        return it == values_.end() ? std::nullopt : std::optional(it->second);
    }

  private:
    std::map<std::string, std::string> values_;
};

PhoneticTables loadTables(const Options& options) {
    if (const auto path = options.get("--tables")) {
        return PhoneticTables::load(*path);
    }
    const auto dir = findConfigDir();
    if (!dir) {
        throw std::runtime_error(
            "cannot find the data folder (config/phonetics/pt-br.visemes next to the program); "
            "set ROSTO_CONFIG_DIR or pass --tables FILE");
    }
    return PhoneticTables::load(*dir / kTablesRelativePath);
}

Transcription readTranscription(const Options& options, std::istream& in) {
    const bool phones = options.has("--phones");
    const bool textgrid = options.has("--textgrid");
    if (phones == textgrid) {
        throw InputError("give exactly one of --phones FILE or --textgrid FILE");
    }
    const std::string path = *options.get(phones ? "--phones" : "--textgrid");
    std::string bytes;
    if (path == "-") {
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } else {
        bytes = readInputFile(path);
    }
    const std::string name = displayName(path);
    return phones ? parsePlainPhones(bytes, name) : parseTextGrid(bytes, name);
}

std::string neighbourGroup(const VisemeTrack& track, const PhoneticTables& tables, long index) {
    if (index < 0 || index >= static_cast<long>(track.phones.size())) {
        return "#";
    }
    return tables.groupOf(track.phones[static_cast<size_t>(index)].phone).representative;
}

std::string formatTrack(const VisemeTrack& track, const PhoneticTables& tables, bool explain) {
    std::ostringstream text;
    text << "start_ms\tduration_ms\tphone\tviseme\timage";
    if (explain) {
        text << "\tleft\tright\trule";
    }
    text << '\n';
    for (size_t i = 0; i < track.phones.size(); ++i) {
        const auto& pv = track.phones[i];
        const auto& viseme = tables.visemes()[pv.viseme];
        text << text::formatMs(pv.timed.startMs) << '\t' << text::formatMs(pv.timed.durationMs)
             << '\t' << tables.phones()[pv.phone].symbol << '\t' << viseme.name << '\t'
             << viseme.index;
        if (explain) {
            const auto kind = tables.groupOf(pv.phone).kind;
            std::string left = "-";
            std::string right = "-";
            if (kind == SegmentKind::Consonant) {
                left = contextClassLetter(pv.context.left);
                right = contextClassLetter(pv.context.right);
            } else if (kind == SegmentKind::Vowel) {
                left = neighbourGroup(track, tables, static_cast<long>(i) - 1);
                right = neighbourGroup(track, tables, static_cast<long>(i) + 1);
            }
            text << '\t' << left << '\t' << right << '\t' << contextRuleName(pv.context.rule);
        }
        text << '\n';
    }
    return text.str();
}

int commandVisemes(const std::vector<std::string>& args, std::istream& in, std::ostream& out) {
    const Options options(
        args, 1,
        {{"--phones", true}, {"--textgrid", true}, {"--explain", false}, {"--tables", true}});
    const Transcription transcription = readTranscription(options, in);
    const PhoneticTables tables = loadTables(options);
    out << formatTrack(buildVisemeTrack(transcription, tables), tables, options.has("--explain"));
    return kExitOk;
}

// Until the kiosk exists, the main job shows the phonetic core on the bundled greeting.
int commandDemo(const std::vector<std::string>& args, std::ostream& out) {
    const Options options(args, 1, {{"--tables", true}});
    const auto dir = findConfigDir();
    if (!dir) {
        throw std::runtime_error(
            "cannot find the data folder (config/ next to the program); set ROSTO_CONFIG_DIR");
    }
    const auto samplePath = (*dir / kDemoSampleRelativePath).string();
    const Transcription transcription = parsePlainPhones(readInputFile(samplePath), samplePath);
    const PhoneticTables tables = loadTables(options);
    const VisemeTrack track = buildVisemeTrack(transcription, tables);
    std::ostringstream text;
    text << "Rosto " << kVersion
         << ": context-dependent visemes of \"Olá, bom dia. Em que posso ajudar?\"\n"
         << "(" << samplePath << ", " << track.phones.size() << " phones, "
         << text::formatMs(track.endMs) << " ms, " << track.keys.size() << " key poses)\n\n"
         << formatTrack(track, tables, true);
    out << text.str();
    return kExitOk;
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
           std::ostream& err) {
    try {
        if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
            (args.empty() ? err : out) << kUsage;
            return args.empty() ? kExitBadInput : kExitOk;
        }
        const std::string& command = args[0];
        if (command == "version" || command == "--version") {
            out << "rosto " << kVersion << '\n';
            return kExitOk;
        }
        if (command == "demo") {
            return commandDemo(args, out);
        }
        if (command == "visemes") {
            return commandVisemes(args, in, out);
        }
        throw InputError("unknown command '" + command + "' (see 'rosto help')");
    } catch (const InputError& e) {
        err << "rosto: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        err << "rosto: error: " << e.what() << '\n';
        return kExitFailure;
    }
}

}  // namespace rosto::app
