#include "rosto/core/image_header.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rosto::core {
namespace {

std::string pngHeader(unsigned width, unsigned height, const char* chunk = "IHDR") {
    std::string h("\x89PNG\r\n\x1a\n\0\0\0\x0d", 12);
    h += chunk;
    for (const unsigned v : {width, height}) {
        for (int shift = 24; shift >= 0; shift -= 8) {
            h += static_cast<char>((v >> shift) & 0xff);
        }
    }
    return h;
}

TEST(ImageHeader, APngSaysItsSizeInItsFirstBytes) {
    EXPECT_EQ(declaredImageSize(pngHeader(8000, 96)), std::make_pair(8000LL, 96LL));
    EXPECT_TRUE(isPng(pngHeader(1, 1)));
    EXPECT_FALSE(isPng(pngHeader(1, 1, "IDAT"))) << "the header chunk comes first";
    EXPECT_FALSE(isPng(pngHeader(1, 1).substr(0, 20))) << "cut short";
    EXPECT_EQ(declaredImageSize("GIF89a, not a PNG"), std::make_pair(0LL, 0LL));
}

TEST(ImageHeader, AJpegSaysItsSizeInItsStartOfFrame) {
    // SOI, then SOF0: length 17, precision 8, height 600, width 800
    const std::string jpeg("\xFF\xD8\xFF\xC0\x00\x11\x08\x02\x58\x03\x20\x03\x01\x22\x00", 15);
    EXPECT_EQ(declaredImageSize(jpeg), std::make_pair(800LL, 600LL));
}

}  // namespace
}  // namespace rosto::core
