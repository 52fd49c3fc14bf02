#include "rosto/tts_bridge/wav.hpp"

#include <cstring>
#include <stdexcept>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"

namespace rosto::tts_bridge {

namespace {

uint32_t le32(std::string_view s, size_t at) {
    return static_cast<uint32_t>(static_cast<unsigned char>(s[at])) |
           static_cast<uint32_t>(static_cast<unsigned char>(s[at + 1])) << 8 |
           static_cast<uint32_t>(static_cast<unsigned char>(s[at + 2])) << 16 |
           static_cast<uint32_t>(static_cast<unsigned char>(s[at + 3])) << 24;
}

uint16_t le16(std::string_view s, size_t at) {
    return static_cast<uint16_t>(static_cast<unsigned char>(s[at]) |
                                 static_cast<unsigned char>(s[at + 1]) << 8);
}

void put32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        s += static_cast<char>((v >> (8 * i)) & 0xFF);
    }
}

void put16(std::string& s, uint16_t v) {
    s += static_cast<char>(v & 0xFF);
    s += static_cast<char>(v >> 8);
}

}  // namespace

PcmAudio readWav(const std::filesystem::path& path) {
    return parseWav(core::readFile(path), path.string());
}

PcmAudio parseWav(std::string_view d, const std::string& name) {
    if (d.size() < 12 || d.compare(0, 4, "RIFF") != 0 || d.compare(8, 4, "WAVE") != 0) {
        throw core::InputError(name, 0, "not a WAV file (no RIFF/WAVE header)");
    }
    uint16_t format = 0;
    uint16_t channels = 0;
    uint32_t rate = 0;
    uint16_t bits = 0;
    bool haveFormat = false;
    size_t dataAt = 0;
    size_t dataSize = 0;
    for (size_t at = 12; at + 8 <= d.size();) {
        const std::string_view id = d.substr(at, 4);
        const size_t size = le32(d, at + 4);
        const size_t body = at + 8;
        if (id == "fmt ") {
            if (size < 16) {
                throw core::InputError(
                    name, 0,
                    "WAV 'fmt ' chunk is " + std::to_string(size) + " bytes, expected at least 16");
            }
            if (size > d.size() - body) {
                throw core::InputError(name, 0,
                                       "WAV 'fmt ' chunk claims " + std::to_string(size) +
                                           " bytes but the file ends " +
                                           std::to_string(d.size() - body) +
                                           " bytes after its start");
            }
            format = le16(d, body);
            channels = le16(d, body + 2);
            rate = le32(d, body + 4);
            bits = le16(d, body + 14);
            if (format == 0xFFFE && size >= 26) {  // WAVE_FORMAT_EXTENSIBLE: the sub-format says
                format = le16(d, body + 24);
            }
            haveFormat = true;
        } else if (id == "data" && dataAt == 0) {
            // chunks come in any order: go on for a 'fmt ' after the data
            dataAt = body;
            dataSize = std::min(size, d.size() - body);  // tolerate a header that overstates it
        }
        at = body + size + (size & 1);
    }
    if (!haveFormat) {
        throw core::InputError(name, 0, "WAV file has no 'fmt ' chunk");
    }
    if (format != 1 || bits != 16) {
        throw core::InputError(name, 0,
                               "unsupported WAV encoding (format " + std::to_string(format) + ", " +
                                   std::to_string(bits) + " bit); expected 16-bit PCM");
    }
    if (channels != 1 && channels != 2) {
        throw core::InputError(name, 0,
                               "unsupported WAV channel count " + std::to_string(channels) +
                                   "; expected mono or stereo");
    }
    if (rate < 4000 || rate > 192000) {
        throw core::InputError(name, 0,
                               "implausible WAV sample rate " + std::to_string(rate) + " Hz");
    }
    if (dataAt == 0) {
        throw core::InputError(name, 0, "WAV file has no 'data' chunk");
    }
    PcmAudio audio;
    audio.sampleRate = static_cast<int>(rate);
    const size_t frames = dataSize / (2u * channels);
    audio.samples.resize(frames);
    for (size_t f = 0; f < frames; ++f) {
        int sum = 0;
        for (size_t c = 0; c < channels; ++c) {
            sum += static_cast<int16_t>(le16(d, dataAt + (f * channels + c) * 2));
        }
        audio.samples[f] = static_cast<int16_t>(sum / channels);
    }
    return audio;
}

void writeWav(const std::filesystem::path& path, int sampleRate,
              const std::vector<int16_t>& samples) {
    std::string d = "RIFF";
    const uint32_t dataBytes = static_cast<uint32_t>(samples.size() * 2);
    put32(d, 36 + dataBytes);
    d += "WAVEfmt ";
    put32(d, 16);
    put16(d, 1);
    put16(d, 1);
    put32(d, static_cast<uint32_t>(sampleRate));
    put32(d, static_cast<uint32_t>(sampleRate) * 2);
    put16(d, 2);
    put16(d, 16);
    d += "data";
    put32(d, dataBytes);
    for (const int16_t s : samples) {
        put16(d, static_cast<uint16_t>(s));
    }
    core::writeFileAtomically(path, d);
}

}  // namespace rosto::tts_bridge
