#pragma once

// Timed phonetic transcriptions: the sequence of (phone, start, duration) that drives the
// animation, read from the plain "PHONE DURATION_MS" format or a Praat TextGrid.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::synth {

// The longest transcription read (an utterance, a recording's TextGrid) and the most phones in
// it: far beyond any kiosk's sentence, and small enough that frames, samples and times stay
// bounded. Times past it are refused where they are read.
inline constexpr double kMaxTranscriptionMs = 30 * 60 * 1000.0;
inline constexpr size_t kMaxPhones = 100'000;

struct TimedPhone {
    std::string symbol;  // as written in the source ("#" for silence)
    double startMs = 0;
    double durationMs = 0;
    int line = 0;  // source line, for error messages; 0 when not from a file
};

struct Transcription {
    std::string source;  // file name or "<stdin>", for error messages
    std::vector<TimedPhone> phones;

    double endMs() const {
        return phones.empty() ? 0 : phones.back().startMs + phones.back().durationMs;
    }
};

// Plain format: one "PHONE DURATION_MS" per line, blank-separated; '#' is silence; blank lines
// are ignored; durations are non-negative integers or decimals. Phones start back to back at 0.
// Throws InputError (source:line) on malformed lines. Symbols are not checked here.
Transcription parsePlainPhones(std::string_view content, const std::string& source);

// Praat TextGrid, long or short text format (UTF-8 or UTF-16 with BOM). Takes the interval tier
// named "phones" or "phone" (any case), else the first interval tier. Empty labels are silence.
Transcription parseTextGrid(std::string_view content, const std::string& source);

std::string displayName(const std::string& path);  // "<stdin>" for "-"

// Throws InputError (source:line) if the phone starting at `startMs` with `durationMs` ends past
// kMaxTranscriptionMs, or if `count` phones are more than kMaxPhones.
void checkTranscriptionBounds(const std::string& source, int line, double startMs,
                              double durationMs, size_t count);

}  // namespace rosto::synth
