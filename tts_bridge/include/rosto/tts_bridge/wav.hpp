#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::tts_bridge {

struct PcmAudio {
    int sampleRate = 0;
    std::vector<int16_t> samples;  // mono
};

// RIFF/WAVE, 16-bit PCM (also WAVE_FORMAT_EXTENSIBLE), any rate, mono or stereo (averaged to
// mono). Throws InputError naming the file and what is wrong.
PcmAudio readWav(const std::filesystem::path& path);

// The same from the file's bytes; `name` is the source named in errors.
PcmAudio parseWav(std::string_view bytes, const std::string& name);

// 16-bit mono PCM; written to a temporary file, then renamed.
void writeWav(const std::filesystem::path& path, int sampleRate,
              const std::vector<int16_t>& samples);

}  // namespace rosto::tts_bridge
