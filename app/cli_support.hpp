#pragma once

// Pieces shared by the subcommands: option parsing and loading the inputs every command needs.

#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rosto/synth/error.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/tts/espeak_speech.hpp"

namespace rosto::app {

// Parsed "--name value" and "--flag" options of one subcommand.
class Options {
  public:
    // `maxPositional` arguments not starting with "--" are kept in order (e.g. the text to say).
    Options(const std::vector<std::string>& args, size_t first,
            const std::map<std::string, bool>& spec, size_t maxPositional = 0) {
        for (size_t i = first; i < args.size(); ++i) {
            std::string name = args[i];
            std::optional<std::string> value;
            if (name.rfind("--", 0) != 0) {
                if (positional_.size() < maxPositional) {
                    positional_.push_back(name);
                    continue;
                }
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

    const std::vector<std::string>& positional() const { return positional_; }

  private:
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

// The tables of --tables FILE, else those of the data folder.
PhoneticTables loadTables(const Options& options);

// The transcription of --phones FILE, --textgrid FILE or --text "..." (spoken by eSpeak NG):
// exactly one; '-' reads `in`.
Transcription readTranscription(const Options& options, std::istream& in);

// Voice settings from config/settings.conf (file:line errors on bad values).
tts::VoiceSettings loadVoiceSettings();

// Warnings from speech synthesis go to standard error, prefixed.
WarningSink warningsTo(std::ostream& err);

// The built-in presenter's image base folder, or a clear error when it was not built.
std::filesystem::path builtInPresenterOrThrow();

// The data folder, or a clear error when it cannot be found.
std::filesystem::path requireConfigDir();

}  // namespace rosto::app
