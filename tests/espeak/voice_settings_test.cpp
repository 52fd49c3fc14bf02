#include "rosto/espeak/voice_settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rosto/core/error.hpp"

namespace rosto::espeak {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& content) {
    try {
        parseVoiceSettings(content, "settings.conf");
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(VoiceSettings, TheShippedFileGivesAnAttendantsVoice) {
    std::ifstream in(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/settings.conf");
    std::stringstream content;
    content << in.rdbuf();
    const auto s = parseVoiceSettings(content.str(), "settings.conf");
    EXPECT_EQ(s.voice, "pt-br");
    EXPECT_EQ(s.rateWpm, 165);
}

TEST(VoiceSettings, ReadsEachKey) {
    const auto s = parseVoiceSettings(
        "; comment\nvoice pt-br\nvariant f3\nrate 80\npitch 0\n"
        "volume 200\n",
        "settings.conf");
    EXPECT_EQ(s.variant, "f3");
    EXPECT_EQ(s.rateWpm, 80);
    EXPECT_EQ(s.pitch, 0);
    EXPECT_EQ(s.volume, 200);
}

TEST(VoiceSettings, BadLinesNameTheFileLineAndWhatWasExpected) {
    EXPECT_THAT(errorOf("rate 165\nrate 451\n"),
                HasSubstr("settings.conf:2: rate: expected a whole number from 80 to 450"));
    EXPECT_THAT(errorOf("pitch 50.5"), HasSubstr("settings.conf:1: pitch: expected a whole"));
    EXPECT_THAT(errorOf("volume 1e308"), HasSubstr("expected a whole number from 0 to 200"));
    EXPECT_THAT(errorOf("pitch 101"), HasSubstr("pitch: expected a whole number from 0 to 100"));
    EXPECT_THAT(errorOf("volume 201"), HasSubstr("volume: expected a whole number from 0 to 200"));
    EXPECT_THAT(errorOf("rate 79"), HasSubstr("rate: expected a whole number from 80 to 450"));
    EXPECT_THAT(errorOf("voice pt"), HasSubstr("European Portuguese"));
    EXPECT_THAT(errorOf("variant f3;rm"), HasSubstr("variant: expected an eSpeak NG voice"));
    EXPECT_THAT(errorOf("speed 3"), HasSubstr("settings.conf:1: unknown setting 'speed'"));
    EXPECT_THAT(errorOf("rate"), HasSubstr("settings.conf:1: expected 'KEY VALUE'"));
}

}  // namespace
}  // namespace rosto::espeak
