#pragma once

#include <string>

#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::cli {

// The viseme track as `rosto visemes` prints it: a header, then one tab-separated row per
// phone; `explain` adds the context (left, right) and the rule that decided.
std::string formatTrack(const synth::VisemeTrack& track, const synth::PhoneticTables& tables,
                        bool explain);

// Timed phones in the plain format that --phones reads.
std::string formatPlainPhones(const synth::Transcription& t);

}  // namespace rosto::cli
