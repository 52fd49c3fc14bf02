#pragma once

// The voice a presenter speaks with (a face and a voice that do not match look dubbed): an
// eSpeak NG variant of the pt-br voice and, optionally, its base pitch. Kept in the image base's
// manifest as "voice VARIANT [pitch N]".

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::synth {

struct PresenterVoice {
    std::string variant;  // letters, digits, '_' or '-': "f3"; empty: the settings'
    int pitch = -1;       // 0..100; -1: the settings'
};

// A name eSpeak NG can take as a voice variant: letters, digits, '_' or '-', at most 32.
bool isVoiceVariantName(std::string_view name);

// What a manifest's voice line must look like, for its error messages.
extern const char* const kVoiceExpected;

// "voice VARIANT [pitch N]" split into fields; nothing when it is not of that shape.
std::optional<PresenterVoice> parseVoiceFields(const std::vector<std::string_view>& fields);

// Only the voice of the base in `dir` (no images decoded): for choosing the speech before the
// base is loaded. InputError for a missing folder or manifest, or a malformed voice line.
PresenterVoice loadPresenterVoice(const std::filesystem::path& dir);

}  // namespace rosto::synth
