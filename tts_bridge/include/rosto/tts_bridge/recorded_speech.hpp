#pragma once

#include <filesystem>

#include "rosto/synth/speech.hpp"

namespace rosto::tts_bridge {

// A real speaker: the WAV plus its phone timing (a TextGrid, or the plain "PHONE DURATION_MS"
// list), as the same Utterance the synthesiser makes. Throws InputError when the timing and the
// audio disagree by more than `tolerance` (5 % by default), saying by how much.
synth::Utterance loadRecordedUtterance(const std::filesystem::path& wav,
                                       const synth::Transcription& phones, double tolerance = 0.05);

}  // namespace rosto::tts_bridge
