#pragma once

// Timed phones → context-dependent visemes → key poses (docs/visemes.md §1-§4). A chain of pure
// passes: resolve symbols, find each consonant's context, pick visemes, place key poses.

#include <string>
#include <vector>

#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {

// Which rule decided a phone's viseme (shown by `rosto visemes --explain`).
enum class ContextRule {
    Pause,           // silence: the rest image
    Vowel,           // vowel in its context-independent viseme
    VowelContext,    // vowel changed by its neighbours (<i2>)
    Onset,           // single onset consonant: (L', R')
    OnsetObstruent,  // obstruent of an onset cluster: (L', R')
    OnsetLiquid,     // liquid of an onset cluster: (R, R)
    Coda,            // closes the syllable of L: (L, L)
    Epenthesis,      // followed by a virtual [i]: (L', [i])
    Lone,            // alone between two pauses (#C#)
};
const char* contextRuleName(ContextRule rule);

struct Context {
    ContextClass left = ContextClass::Pause;
    ContextClass right = ContextClass::Pause;
    ContextRule rule = ContextRule::Pause;
};

struct PhoneViseme {
    TimedPhone timed;
    PhoneId phone = 0;
    VisemeId viseme = 0;
    Context context;
};

struct KeyPose {
    double timeMs = 0;
    VisemeId viseme = 0;
};

struct VisemeTrack {
    std::vector<PhoneViseme> phones;  // one per input phone, in order
    std::vector<KeyPose> keys;        // non-decreasing times; rest at both borders
    double startMs = 0;
    double endMs = 0;
};

struct TrackOptions {
    // A pause longer than twice this holds the rest pose from `ramp` after its start to `ramp`
    // before its end, instead of passing through rest only at its middle.
    double pauseRampMs = 80;
};

// Maps written symbols to phones; throws InputError (source:line) for an unknown symbol,
// listing the accepted ones.
std::vector<PhoneId> resolvePhones(const Transcription& t, const PhoneticTables& tables);

// The consonant context procedure of docs/visemes.md §3.3 and the vowel rules, for a phone
// sequence.
std::vector<Context> findContexts(const std::vector<PhoneId>& phones, const PhoneticTables& tables);

VisemeTrack buildVisemeTrack(const Transcription& t, const PhoneticTables& tables,
                             const TrackOptions& options = {});

// Barge-in: the track as it continues when speech stops at `atMs`. The pose at `atMs` is kept
// (nothing jumps), the movement under way ends within rampMs / 2, then the mouth morphs to rest
// over `rampMs`. Only times from `atMs` on are meaningful.
VisemeTrack interruptedAt(const VisemeTrack& track, double atMs, VisemeId rest,
                          double rampMs = 120);

}  // namespace rosto::synth
