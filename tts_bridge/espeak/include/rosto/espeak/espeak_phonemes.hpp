#pragma once

// eSpeak NG pt-br phoneme mnemonics → the IPA phones of the phonetic tables, as decided in the
// docs/espeak-ptbr.md: diphthongs split, "l j" before a vowel is ʎ, N nasalises its vowel,
// @- and ; give their time to their neighbours, short pauses too, long ones become '#'.

#include <string>
#include <vector>

#include "rosto/synth/speech.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::espeak {

struct RawPhoneme {
    std::string mnemonic;
    double startMs;  // from the start of the utterance
};

struct PhonemeMapOptions {
    // A pause shorter than this inside an utterance is not a mouth closure: its time goes to its
    // neighbours. Closing and reopening the lips takes about this long.
    double minRestPauseMs = 80;
};

// `events` in time order; `endMs` is where the last one ends (the audio length). The result's
// durations add up to endMs exactly. Unknown mnemonics are reported through `warn` and mapped to
// the nearest known one (by dropping trailing modifier characters), else to silence.
synth::Transcription mapEspeakPhonemes(const std::vector<RawPhoneme>& events, double endMs,
                                       const core::WarningSink& warn,
                                       const PhonemeMapOptions& options = {});

}  // namespace rosto::espeak
