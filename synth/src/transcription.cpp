#include "rosto/synth/transcription.hpp"

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::synth {

std::string displayName(const std::string& path) {
    return path == "-" ? "<stdin>" : path;
}

Transcription parsePlainPhones(std::string_view content, const std::string& source) {
    const std::string decoded = core::text::decodeTextFile(content, source);
    Transcription t;
    t.source = source;
    double clock = 0;
    for (const auto& line : core::text::splitLines(decoded)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields.empty()) {
            continue;
        }
        if (fields.size() != 2) {
            throw core::InputError(source, line.number,
                                   "expected 'PHONE DURATION_MS' (two fields), found " +
                                       std::to_string(fields.size()) + " field" +
                                       (fields.size() == 1 ? "" : "s") + ": '" +
                                       std::string(core::text::trim(line.text)) + "'");
        }
        const auto duration = core::text::parseDecimal(fields[1]);
        if (!duration) {
            std::string hint;
            if (fields[1].find(',') != std::string_view::npos) {
                hint = " (use a point as decimal separator, not a comma)";
            } else if (!fields[1].empty() && fields[1][0] == '-') {
                hint = " (durations must be >= 0)";
            }
            throw core::InputError(source, line.number,
                                   "bad duration '" + std::string(fields[1]) +
                                       "': expected milliseconds as a number >= 0 like 85 or 85.5" +
                                       hint);
        }
        t.phones.push_back({std::string(fields[0]), clock, *duration, line.number});
        clock += *duration;
    }
    if (t.phones.empty()) {
        throw core::InputError(source, 0, "no phones: expected lines of 'PHONE DURATION_MS'");
    }
    return t;
}

}  // namespace rosto::synth
