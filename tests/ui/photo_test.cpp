// Photos through SDL2_image and libexif: Debian's face photos (JPEG), an EXIF orientation tag
// spliced into a copy the way phones write it, and files that are not photos.

#include "rosto/ui/photo.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "rosto/core/error.hpp"
#include "support/exif.hpp"
#include "support/temp_dir.hpp"

namespace rosto::ui {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kDebianFaces = "/usr/share/doc/libdlib19.1/examples/faces";

// A 2x3 image whose pixels say where they came from: red = x, green = y.
synth::RgbaImage numbered(int w, int h) {
    synth::RgbaImage image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            uint8_t* p = image.at(x, y);
            p[0] = static_cast<uint8_t>(x), p[1] = static_cast<uint8_t>(y), p[2] = 0, p[3] = 255;
        }
    }
    return image;
}

bool from(const synth::RgbaImage& image, int x, int y, int sx, int sy) {
    return image.at(x, y)[0] == sx && image.at(x, y)[1] == sy;
}

// What a viewer does with each tag, corner by corner (TIFF 6.0, tag 274).
TEST(Photo, ExifOrientationTurnsThePictureUpright) {
    const synth::RgbaImage stored = numbered(2, 3);  // the stored top-left is (0, 0)
    EXPECT_TRUE(from(uprightByExif(stored, 1), 0, 0, 0, 0));
    const auto mirrored = uprightByExif(stored, 2);  // mirrored left to right
    EXPECT_TRUE(from(mirrored, 0, 0, 1, 0));
    const auto halfTurn = uprightByExif(stored, 3);  // upside down
    EXPECT_TRUE(from(halfTurn, 0, 0, 1, 2));
    // 6: the camera was turned: the stored top row becomes the right-hand column
    const auto clockwise = uprightByExif(stored, 6);
    ASSERT_EQ(clockwise.width, 3);
    ASSERT_EQ(clockwise.height, 2);
    EXPECT_TRUE(from(clockwise, 2, 0, 0, 0));
    EXPECT_TRUE(from(clockwise, 2, 1, 1, 0));
    EXPECT_TRUE(from(clockwise, 0, 0, 0, 2));
    // 8: the stored top row becomes the left-hand column, read upwards
    const auto anticlockwise = uprightByExif(stored, 8);
    EXPECT_TRUE(from(anticlockwise, 0, 1, 0, 0));
    EXPECT_TRUE(from(anticlockwise, 0, 0, 1, 0));
    EXPECT_TRUE(from(uprightByExif(stored, 5), 0, 0, 0, 0));  // transposed
    EXPECT_TRUE(from(uprightByExif(stored, 5), 2, 1, 1, 2));
    EXPECT_TRUE(from(uprightByExif(stored, 7), 0, 0, 1, 2));  // transversed
    EXPECT_TRUE(from(uprightByExif(stored, 9), 1, 2, 1, 2)) << "an unknown value: as it is";
}

TEST(Photo, APhonesPortraitIsReadUpright) {
    const auto original = kDebianFaces / "2008_002470.jpg";
    if (!std::filesystem::exists(original)) {
        GTEST_SKIP() << original << " is missing (Debian package libdlib-dev)";
    }
    std::ifstream in(original, std::ios::binary);
    const std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    test::TempDir dir;
    const auto turned = dir.path() / "retrato.jpg";
    std::ofstream(turned, std::ios::binary) << test::withExifOrientation(jpeg, 6);
    const Photo plain = loadPhoto(original);
    EXPECT_EQ(plain.exifOrientation, 1);
    EXPECT_EQ(plain.image.width, 500);
    EXPECT_EQ(plain.image.height, 332);
    const Photo upright = loadPhoto(turned);
    EXPECT_EQ(upright.exifOrientation, 6);
    ASSERT_EQ(upright.image.width, 332);
    ASSERT_EQ(upright.image.height, 500);
    // the same decoded pixels, turned: the stored top-left is now the top-right
    EXPECT_EQ(std::memcmp(upright.image.at(331, 0), plain.image.at(0, 0), 4), 0);
    EXPECT_EQ(std::memcmp(upright.image.at(0, 499), plain.image.at(499, 331), 4), 0);
}

// The report's thumbnails: a JPEG in memory that reads back as the same picture (JPEG is lossy:
// flat patches come back within a few levels), and with an EXIF tag added, upright.
TEST(Photo, EncodedJpegReadsBack) {
    synth::RgbaImage image(64, 48);
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            uint8_t* p = image.at(x, y);
            p[0] = x < 32 ? 200 : 30, p[1] = y < 24 ? 180 : 60, p[2] = 90, p[3] = 255;
        }
    }
    const std::string jpeg = encodeJpeg(image, 90);
    ASSERT_GE(jpeg.size(), 4u);
    EXPECT_EQ(jpeg.substr(0, 2), "\xFF\xD8") << "a JPEG starts with SOI";
    test::TempDir dir;
    std::ofstream(dir.path() / "a.jpg", std::ios::binary) << jpeg;
    std::ofstream(dir.path() / "b.jpg", std::ios::binary) << test::withExifOrientation(jpeg, 6);
    const Photo back = loadPhoto(dir.path() / "a.jpg");
    ASSERT_EQ(back.image.width, 64);
    ASSERT_EQ(back.image.height, 48);
    for (const auto& [x, y] :
         {std::pair{8, 8}, std::pair{56, 8}, std::pair{8, 40}, std::pair{56, 40}}) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(back.image.at(x, y)[c], image.at(x, y)[c], 6) << x << "," << y << " " << c;
        }
    }
    const Photo turned = loadPhoto(dir.path() / "b.jpg");
    EXPECT_EQ(turned.exifOrientation, 6);
    EXPECT_EQ(turned.image.width, 48);
    EXPECT_EQ(turned.image.height, 64);
}

TEST(Photo, RefusesWhatIsNotAPhotoNamingTheFile) {
    test::TempDir dir;
    const auto text = dir.path() / "notas.jpg";
    std::ofstream(text) << "isto não é uma foto\n";
    try {
        loadPhoto(text);
        FAIL() << "a text file was read as a photo";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("notas.jpg"));
        EXPECT_THAT(e.what(), HasSubstr("JPEG or PNG expected"));
    }
    EXPECT_THROW(loadPhoto(dir.path() / "nada.jpg"), core::InputError);
    // a 1x1 BMP that SDL2_image could decode: not a format whose size is checked first
    std::string bmp = "BM";
    const auto le32 = [](uint32_t v) {
        return std::string{static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF),
                           static_cast<char>((v >> 16) & 0xFF), static_cast<char>(v >> 24)};
    };
    bmp += le32(58) + le32(0) + le32(54);  // file size, reserved, offset
    bmp += le32(40) + le32(1) + le32(1) + std::string("\1\0\x18\0", 4);  // 1x1, 24 bit
    bmp += le32(0) + le32(4) + le32(2835) + le32(2835) + le32(0) + le32(0);
    bmp += std::string("\x10\x20\x30\0", 4);
    std::ofstream(dir.path() / "foto.bmp", std::ios::binary) << bmp;
    EXPECT_THROW(loadPhoto(dir.path() / "foto.bmp"), core::InputError);
    EXPECT_THROW(loadPhoto(dir.path()), core::InputError) << "a folder";
}

// A file that claims a huge size is refused from its header, before the decoder allocates.
TEST(Photo, RefusesAHugeDeclaredSizeBeforeDecoding) {
    test::TempDir dir;
    const auto file = dir.path() / "enorme.png";
    std::string png("\x89PNG\r\n\x1a\n", 8);
    png += std::string("\0\0\0\x0dIHDR", 8);
    png += std::string("\0\0\x4e\x20\0\0\x4e\x20", 8);  // 20000 x 20000
    png += std::string("\x08\x06\0\0\0", 5) + std::string(4, '\0');
    std::ofstream(file, std::ios::binary) << png;
    try {
        loadPhoto(file);
        FAIL() << "a 400-megapixel claim was decoded";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("enorme.png"));
        EXPECT_THAT(e.what(), HasSubstr("20000x20000"));
    }
}

TEST(Photo, RefusesAHugeDeclaredJpegBeforeDecoding) {
    const auto original = kDebianFaces / "2008_002470.jpg";
    if (!std::filesystem::exists(original)) {
        GTEST_SKIP() << original << " is missing (Debian package libdlib-dev)";
    }
    std::ifstream in(original, std::ios::binary);
    std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t frame = jpeg.find("\xFF\xC0");  // baseline start of frame
    ASSERT_NE(frame, std::string::npos);
    jpeg.replace(frame + 5, 4, "\x4e\x20\x4e\x20");  // height, width: 20000
    test::TempDir dir;
    std::ofstream(dir.path() / "enorme.jpg", std::ios::binary) << jpeg;
    try {
        loadPhoto(dir.path() / "enorme.jpg");
        FAIL() << "a 400-megapixel JPEG was decoded";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("20000x20000"));
    }
}

TEST(Photo, ReadsAPortraitPng) {
    const Photo photo = loadPhoto(std::filesystem::path(ROSTO_TEST_DATA_DIR) / "faces/luciano.png");
    EXPECT_EQ(photo.image.width, 400);
    EXPECT_EQ(photo.image.height, 400);
    EXPECT_EQ(photo.exifOrientation, 1);
}

}  // namespace
}  // namespace rosto::ui
