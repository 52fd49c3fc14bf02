#include "rosto/synth/transcription.hpp"

#include <cmath>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::synth {

std::string displayName(const std::string& path) {
    return path == "-" ? "<stdin>" : path;
}

void checkTranscriptionBounds(const std::string& source, int line, double startMs,
                              double durationMs, size_t count) {
    if (count > kMaxPhones) {
        throw core::InputError(source, line,
                               "more than " + std::to_string(kMaxPhones) +
                                   " phones: longer than this program reads in one transcription");
    }
    const double endMs = startMs + durationMs;
    if (!(startMs >= 0) || !(durationMs >= 0) || !(endMs <= kMaxTranscriptionMs)) {
        const std::string end = std::isfinite(endMs) ? core::text::formatMs(endMs) + " ms"
                                                     : "a time beyond any number of ms";
        throw core::InputError(source, line,
                               "the phone ends at " + end +
                                   ", past the longest transcription this program reads (" +
                                   core::text::formatMs(kMaxTranscriptionMs) + " ms, 30 minutes)");
    }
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
                                       (fields.size() == 1 ? "" : "s") + ": " +
                                       core::text::echoed(core::text::trim(line.text)));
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
                                   "bad duration " + core::text::echoed(fields[1]) +
                                       ": expected milliseconds as a number >= 0 like 85 or 85.5" +
                                       hint);
        }
        checkTranscriptionBounds(source, line.number, clock, *duration, t.phones.size() + 1);
        t.phones.push_back({std::string(fields[0]), clock, *duration, line.number});
        clock += *duration;
    }
    if (t.phones.empty()) {
        throw core::InputError(source, 0, "no phones: expected lines of 'PHONE DURATION_MS'");
    }
    return t;
}

}  // namespace rosto::synth
