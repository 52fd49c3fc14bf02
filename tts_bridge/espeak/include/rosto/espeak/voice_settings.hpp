#pragma once

// The voice part of the data folder's settings.conf: "KEY VALUE" lines (voice, variant, rate,
// pitch, volume), ';' comment lines.

#include <string>
#include <string_view>

namespace rosto::espeak {

struct VoiceSettings {
    std::string voice = "pt-br";  // never "pt": that is European Portuguese, another phoneme table
    std::string variant;          // an eSpeak NG voice variant ("f3": a woman's voice); none: ""
    int rateWpm = 165;            // eSpeak's range 80..450
    int pitch = 50;               // 0..100
    int volume = 100;             // 0..200
};

// Settings from the file's decoded text; InputError naming `name` and the line for an unknown
// key, a malformed line or a value out of range.
VoiceSettings parseVoiceSettings(std::string_view content, const std::string& name);

}  // namespace rosto::espeak
