#include "rosto/synth/phone_symbol.hpp"

#include <gtest/gtest.h>

namespace rosto::synth {
namespace {

TEST(NormalizePhoneSymbol, EquatesIpaSpellings) {
    // precomposed ĩ (U+0129) and i + combining tilde
    EXPECT_EQ(normalizePhoneSymbol("\xC4\xA9"), "i\xCC\x83");
    // tie bar removed: t͡ʃ → tʃ
    EXPECT_EQ(normalizePhoneSymbol("t\xCD\xA1\xCA\x83"), "t\xCA\x83");
    // stress and length marks removed
    EXPECT_EQ(normalizePhoneSymbol("\xCB\x88"
                                   "a\xCB\x90"),
              "a");
    // ĩ̯ written with the marks in either order
    EXPECT_EQ(normalizePhoneSymbol("i\xCC\x83\xCC\xAF"), normalizePhoneSymbol("i\xCC\xAF\xCC\x83"));
}

}  // namespace
}  // namespace rosto::synth
