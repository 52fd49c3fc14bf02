#include "rosto/tts_bridge/recorded_speech.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/error.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "support/temp_dir.hpp"

namespace rosto::tts_bridge {
namespace {

using ::testing::HasSubstr;

synth::Transcription phonesLasting(double ms) {
    return synth::parsePlainPhones(
        "p " + std::to_string(ms / 2) + "\na " + std::to_string(ms / 2) + "\n", "rec.phones");
}

// A hand-built WAV: `channels` interleaved, 16-bit.
void writeRawWav(const std::filesystem::path& p, int rate, int channels,
                 const std::vector<int16_t>& interleaved, int bits = 16, int format = 1) {
    std::string d = "RIFF";
    const auto put32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i)
            d += static_cast<char>((v >> (8 * i)) & 0xFF);
    };
    const auto put16 = [&](uint16_t v) {
        d += static_cast<char>(v & 0xFF);
        d += static_cast<char>(v >> 8);
    };
    put32(static_cast<uint32_t>(36 + interleaved.size() * 2));
    d += "WAVEfmt ";
    put32(16);
    put16(static_cast<uint16_t>(format));
    put16(static_cast<uint16_t>(channels));
    put32(static_cast<uint32_t>(rate));
    put32(static_cast<uint32_t>(rate * channels * 2));
    put16(static_cast<uint16_t>(channels * 2));
    put16(static_cast<uint16_t>(bits));
    d += "LIST";  // an extra chunk before data, as many recorders write
    put32(4);
    d += "INFO";
    d += "data";
    put32(static_cast<uint32_t>(interleaved.size() * 2));
    for (const int16_t s : interleaved)
        put16(static_cast<uint16_t>(s));
    std::ofstream(p, std::ios::binary) << d;
}

TEST(Wav, RoundTripsMono) {
    test::TempDir dir;
    const std::vector<int16_t> samples = {0, 1000, -1000, 32767, -32768};
    writeWav(dir.path() / "a.wav", 16000, samples);
    const PcmAudio a = readWav(dir.path() / "a.wav");
    EXPECT_EQ(a.sampleRate, 16000);
    EXPECT_EQ(a.samples, samples);
}

TEST(Wav, StereoIsAveragedToMono) {
    test::TempDir dir;
    writeRawWav(dir.path() / "s.wav", 44100, 2, {100, 300, -50, -150, 32767, 32767});
    const PcmAudio a = readWav(dir.path() / "s.wav");
    EXPECT_EQ(a.sampleRate, 44100);
    EXPECT_EQ(a.samples, (std::vector<int16_t>{200, -100, 32767}));
}

std::string readError(const std::filesystem::path& p) {
    try {
        readWav(p);
    } catch (const core::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "read";
    return "";
}

TEST(Wav, RejectsWhatItCannotRead) {
    test::TempDir dir;
    std::ofstream(dir.path() / "text.wav") << "hello";
    EXPECT_THAT([&] { readWav(dir.path() / "text.wav"); }, ::testing::Throws<core::InputError>());
    writeRawWav(dir.path() / "f32.wav", 16000, 1, {0, 0}, 32, 3);
    try {
        readWav(dir.path() / "f32.wav");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(),
                    HasSubstr("unsupported WAV encoding (format 3, 32 bit); expected 16-bit PCM"));
    }
    // 16 bits but not PCM (format 6, A-law, as an encoder may mislabel it): refused by its tag
    writeRawWav(dir.path() / "alaw16.wav", 16000, 1, {0, 0}, 16, 6);
    EXPECT_THAT(readError(dir.path() / "alaw16.wav"),
                HasSubstr("unsupported WAV encoding (format 6, 16 bit); expected 16-bit PCM"));
    writeRawWav(dir.path() / "6ch.wav", 16000, 6, {0, 0, 0, 0, 0, 0});
    EXPECT_THROW(readWav(dir.path() / "6ch.wav"), core::InputError);
    EXPECT_THROW(readWav(dir.path() / "missing.wav"), core::InputError);
}

std::string fromHex(const std::string& hex) {
    std::string out;
    for (size_t i = 0; i + 1 < hex.size(); i += 2) {
        out += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
    }
    return out;
}

// Chunk sizes are checked against the file before anything is read through them.
TEST(Wav, AChunkLargerThanTheFileIsNamed) {
    test::TempDir dir;
    // 36 bytes: an extensible 'fmt ' chunk that claims 40 bytes (it once read past the buffer)
    std::ofstream(dir.path() / "short.wav", std::ios::binary)
        << fromHex("524946461c00000057415645666d742028000000feff0100803e0000007d000002001000");
    EXPECT_THAT(readError(dir.path() / "short.wav"),
                HasSubstr("WAV 'fmt ' chunk claims 40 bytes but the file ends 16 bytes after its "
                          "start"));
    std::ofstream(dir.path() / "tiny.wav", std::ios::binary)
        << fromHex("524946461c00000057415645666d74200800000001000100");
    EXPECT_THAT(readError(dir.path() / "tiny.wav"),
                HasSubstr("WAV 'fmt ' chunk is 8 bytes, expected at least 16"));
}

// RIFF chunks may come in any order: 'data' before 'fmt ' is a valid file.
TEST(Wav, DataBeforeFormatIsRead) {
    test::TempDir dir;
    std::ofstream(dir.path() / "order.wav", std::ios::binary) << fromHex(
        "5249464630000000574156456461746104000000e80318fc666d74201000"
        "000001000100803e0000007d000002001000");
    const PcmAudio a = readWav(dir.path() / "order.wav");
    EXPECT_EQ(a.sampleRate, 16000);
    EXPECT_EQ(a.samples, (std::vector<int16_t>{1000, -1000}));
}

TEST(RecordedSpeech, LoadsAudioWithItsPhones) {
    test::TempDir dir;
    writeWav(dir.path() / "r.wav", 16000, std::vector<int16_t>(16000, 5));  // 1 s
    const synth::Utterance u = loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(1030));
    EXPECT_EQ(u.sampleRate, 16000);
    EXPECT_DOUBLE_EQ(u.audioMs(), 1000);
    EXPECT_EQ(u.phones.phones.size(), 2u);
}

// The 5 % boundary itself: 50 ms on a 1000 ms recording is accepted either way, 51 ms is not.
TEST(RecordedSpeech, FivePercentIsTheBoundary) {
    test::TempDir dir;
    writeWav(dir.path() / "r.wav", 16000, std::vector<int16_t>(16000, 5));
    EXPECT_NO_THROW(loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(1050)));
    EXPECT_NO_THROW(loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(950)));
    EXPECT_THROW(loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(1051)),
                 core::InputError);
    EXPECT_THROW(loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(949)), core::InputError);
}

TEST(RecordedSpeech, MismatchOver5PercentSaysByHowMuch) {
    test::TempDir dir;
    writeWav(dir.path() / "r.wav", 16000, std::vector<int16_t>(16000, 5));
    try {
        loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(1200));
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("rec.phones: the phones last 1200 ms but"));
        EXPECT_THAT(e.what(), HasSubstr("lasts 1000 ms: 200 ms (20 %) longer"));
    }
    try {
        loadRecordedUtterance(dir.path() / "r.wav", phonesLasting(900));
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("100 ms (10 %) shorter"));
    }
}

}  // namespace
}  // namespace rosto::tts_bridge
