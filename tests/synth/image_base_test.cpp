#include "rosto/synth/image_base.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/error.hpp"
#include "rosto/synth/png_io.hpp"
#include "support/synthetic_base.hpp"
#include "support/temp_dir.hpp"
#include "synth/helpers.hpp"

namespace rosto::synth {
namespace {

using test::shippedTables;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class ImageBaseFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        original = test::makeSyntheticBase(shippedTables(), {160, 200, 40, 100, 80, 70});
        dir = temp.path() / "base";
        saveImageBase(original, shippedTables(), dir);
        manifest = test::readFile((dir / kManifestName).string());
    }

    void writeManifest(const std::string& text) {
        std::ofstream(dir / kManifestName, std::ios::binary) << text;
    }

    void replaceInManifest(const std::string& from, const std::string& to) {
        const auto at = manifest.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        writeManifest(std::string(manifest).replace(at, from.size(), to));
    }

    std::string loadError() {
        try {
            loadImageBase(dir, shippedTables());
        } catch (const core::InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "the broken base loaded";
        return "";
    }

    test::TempDir temp;
    ImageBase original;
    fs::path dir;
    std::string manifest;
};

TEST_F(ImageBaseFiles, TheVoiceRoundTripsAndIsReadAlone) {
    EXPECT_TRUE(loadPresenterVoice(dir).variant.empty()) << "no voice line: the settings' voice";
    ImageBase withVoice = original;
    withVoice.voice = {"f3", 62};
    const fs::path other = temp.path() / "with-voice";
    saveImageBase(withVoice, shippedTables(), other);
    EXPECT_THAT(test::readFile((other / kManifestName).string()),
                HasSubstr("\nvoice     f3 pitch 62\n"));
    const ImageBase loaded = loadImageBase(other, shippedTables());
    EXPECT_EQ(loaded.voice.variant, "f3");
    EXPECT_EQ(loaded.voice.pitch, 62);
    EXPECT_EQ(loadPresenterVoice(other).variant, "f3");
    EXPECT_EQ(loadPresenterVoice(other).pitch, 62);
}

TEST_F(ImageBaseFiles, ABadVoiceLineNamesTheLine) {
    for (const char* bad : {"voice f3 pitch 101", "voice f3 pitch", "voice f3;rm", "voice"}) {
        replaceInManifest("consent", std::string(bad) + "\nconsent");
        EXPECT_THAT(loadError(),
                    HasSubstr("manifest.txt:5: voice: expected 'voice VARIANT [pitch N]'"))
            << bad;
    }
}

// A session's smile photo measures the sitter's smile; the manifest keeps it, bounded.
TEST_F(ImageBaseFiles, TheSmileRoundTripsAndABadOneNamesTheLine) {
    EXPECT_FALSE(loadImageBase(dir, shippedTables()).smile.has_value()) << "none: the defaults";
    ImageBase smiling = original;
    smiling.smile = SmileShape{0.05, 0.07, 0.02};
    const fs::path other = temp.path() / "smiling";
    saveImageBase(smiling, shippedTables(), other);
    EXPECT_THAT(test::readFile((other / kManifestName).string()),
                HasSubstr("\nsmile     0.0500 0.0700 0.0200\n"));
    const ImageBase loaded = loadImageBase(other, shippedTables());
    ASSERT_TRUE(loaded.smile.has_value());
    EXPECT_DOUBLE_EQ(loaded.smile->up, 0.07);
    for (const char* bad : {"smile 0.05 0.07", "smile 0.05 0.2 0.01", "smile -0.01 0.05 0.01",
                            "smile 0.05 nan 0.01", "smile a b c"}) {
        replaceInManifest("consent", std::string(bad) + "\nconsent");
        EXPECT_THAT(loadError(), HasSubstr("manifest.txt:5: smile: expected 'smile OUT UP LIDS', "
                                           "each 0-0.15 of the distance between the eyes"))
            << bad;
    }
    ImageBase tooWide = original;
    tooWide.smile = SmileShape{0.5, 0.06, 0.01};
    EXPECT_THROW(saveImageBase(tooWide, shippedTables(), temp.path() / "wide"),
                 std::invalid_argument);
}

TEST_F(ImageBaseFiles, RoundTripsThroughTheFolderFormat) {
    const ImageBase loaded = loadImageBase(dir, shippedTables());
    EXPECT_EQ(loaded.presenter, original.presenter);
    EXPECT_EQ(loaded.consent, original.consent);
    EXPECT_EQ(loaded.anchorNames, original.anchorNames);
    EXPECT_EQ(loaded.cropX, 40);
    EXPECT_EQ(loaded.cropY, 100);
    EXPECT_EQ(loaded.face.pixels, original.face.pixels);
    EXPECT_EQ(loaded.mask.pixels, original.mask.pixels);
    ASSERT_EQ(loaded.mouths.size(), 34u);
    for (size_t v = 0; v < 34; ++v) {
        EXPECT_EQ(loaded.mouths[v].image.pixels, original.mouths[v].image.pixels) << v;
        for (size_t a = 0; a < 5; ++a) {
            EXPECT_NEAR(loaded.mouths[v].anchors[a].x, original.mouths[v].anchors[a].x, 1e-3);
            EXPECT_NEAR(loaded.mouths[v].anchors[a].y, original.mouths[v].anchors[a].y, 1e-3);
        }
    }
    EXPECT_THAT(manifest, HasSubstr("viseme ʃ1 visemes/14.png"));
}

TEST_F(ImageBaseFiles, SaveRefusesANonEmptyFolder) {
    EXPECT_THROW(saveImageBase(original, shippedTables(), dir), core::InputError);
    EXPECT_TRUE(fs::exists(dir / "visemes" / "01.png"));  // nothing the user had is lost
}

TEST_F(ImageBaseFiles, MissingManifestOrFolder) {
    fs::remove(dir / kManifestName);
    EXPECT_THAT(loadError(), HasSubstr("manifest.txt: cannot open the image base manifest"));
    EXPECT_THROW(loadImageBase(temp.path() / "nowhere", shippedTables()), core::InputError);
}

TEST_F(ImageBaseFiles, UnsupportedVersion) {
    replaceInManifest("rosto-image-base 1", "rosto-image-base 7");
    EXPECT_THAT(loadError(),
                HasSubstr("manifest.txt:1: unsupported image base format version '7'"));
}

TEST_F(ImageBaseFiles, MissingViseme) {
    replaceInManifest("viseme ʎ2 visemes/17.png", "; viseme ʎ2 visemes/17.png");
    EXPECT_THAT(loadError(), HasSubstr("viseme 'ʎ2': missing"));
}

TEST_F(ImageBaseFiles, DuplicateAndUnknownViseme) {
    replaceInManifest("viseme ʎ2 visemes/17.png", "viseme ʎ1 visemes/17.png");
    const std::string e = loadError();
    EXPECT_THAT(e, HasSubstr("viseme 'ʎ1': given twice (first at line"));
    EXPECT_THAT(e, HasSubstr("viseme 'ʎ2': missing"));
    EXPECT_THAT(e, HasSubstr("(2 problems)"));  // every problem, not just the first
    replaceInManifest("viseme ʎ2 visemes/17.png", "viseme x9 visemes/17.png");
    EXPECT_THAT(loadError(), HasSubstr("viseme 'x9': not a viseme of the phonetic tables"));
}

TEST_F(ImageBaseFiles, AnchorOutsideTheCrop) {
    const auto line = manifest.substr(manifest.find("viseme a visemes/26.png"));
    const auto first = line.substr(0, line.find('\n'));
    const auto fields = first.substr(first.find(".png ") + 5);
    replaceInManifest(first, "viseme a visemes/26.png 400,20" + fields.substr(fields.find(' ')));
    EXPECT_THAT(loadError(),
                HasSubstr("viseme 'a': anchor P1 at (400, 20) is outside the 80x70 crop"));
}

TEST_F(ImageBaseFiles, WrongAnchorCountAndMalformedAnchor) {
    replaceInManifest("anchors   P1 P2 P3 P4 P5", "anchors   P1 P2 P3 P4 P5 P6");
    EXPECT_THAT(loadError(), HasSubstr("viseme '#': 5 anchors, expected 6"));
    const auto at = manifest.find("viseme p1 visemes/02.png ") +
                    std::string("viseme p1 visemes/02.png ").size();
    writeManifest(std::string(manifest).insert(at, "12;13 "));
    EXPECT_THAT(loadError(), HasSubstr("manifest.txt:13: viseme 'p1': anchor '12;13' is not X,Y"));
}

TEST_F(ImageBaseFiles, DegenerateAnchors) {
    const auto line = manifest.substr(manifest.find("viseme o visemes/34.png"));
    replaceInManifest(line.substr(0, line.find('\n')),
                      "viseme o visemes/34.png 1,1 2,2 3,3 4,4 5,5");
    EXPECT_THAT(loadError(), HasSubstr("viseme 'o': anchors are degenerate"));
}

TEST_F(ImageBaseFiles, VisemeImageOfTheWrongSize) {
    writePng(dir / "visemes" / "05.png", RgbaImage(81, 70));
    EXPECT_THAT(
        loadError(),
        HasSubstr("viseme 'f2' (visemes/05.png): image is 81x70, expected the crop size 80x70"));
}

TEST_F(ImageBaseFiles, MaskOfTheWrongSizeOrColour) {
    writePng(dir / "mask.png", GreyImage(80, 71));
    EXPECT_THAT(loadError(),
                HasSubstr("mask (mask.png): image is 80x71, expected the crop size 80x70"));
    writePng(dir / "mask.png", RgbaImage(80, 70));
    EXPECT_THAT(loadError(), HasSubstr("mask: " + (dir / "mask.png").string() +
                                       ": expected an 8-bit greyscale PNG"));
}

TEST_F(ImageBaseFiles, MissingOrCorruptImageFiles) {
    fs::remove(dir / "face.png");
    std::ofstream(dir / "visemes" / "09.png") << "not a png";
    const std::string e = loadError();
    EXPECT_THAT(e, HasSubstr("face: " + (dir / "face.png").string() + ": file not found"));
    EXPECT_THAT(e, HasSubstr("viseme 's2': " + (dir / "visemes" / "09.png").string() +
                             ": not a readable PNG"));
}

TEST_F(ImageBaseFiles, CropOutsideTheFace) {
    replaceInManifest("crop      40 100 80 70", "crop      100 100 80 70");
    EXPECT_THAT(loadError(),
                HasSubstr("crop: 80x70 at (100, 100) does not fit inside the 160x200 face"));
}

// The crop's numbers are any int: the fit check must not overflow (it once did, and the renderer
// then read far outside the face).
TEST_F(ImageBaseFiles, CropAtTheIntegerLimitIsRefused) {
    replaceInManifest("crop      40 100 80 70", "crop      2147483647 2147483647 80 70");
    EXPECT_THAT(loadError(), HasSubstr("crop: 80x70 at (2147483647, 2147483647) does not fit "
                                       "inside the 160x200 face"));
}

// A base names its files relative to its folder and may not reach outside it.
TEST_F(ImageBaseFiles, FilesOutsideTheFolderAreRefusedUnopened) {
    const std::string outside = (temp.path() / "outside.png").string();
    writePng(outside, original.face);
    fs::create_symlink(outside, dir / "link.png");
    fs::create_directory(dir / "folder.png");
    std::string m = manifest;
    const auto swap = [&](const std::string& from, const std::string& to) {
        const auto at = m.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        m.replace(at, from.size(), to);
    };
    swap("visemes/01.png", outside);           // absolute
    swap("visemes/02.png", "../outside.png");  // through ..
    swap("visemes/03.png", "link.png");        // a link that leads out
    swap("visemes/04.png", "folder.png");      // a folder
    writeManifest(m);
    const std::string e = loadError();
    EXPECT_THAT(e, HasSubstr("viseme '#': '" + outside +
                             "': an absolute path; expected a file "
                             "name inside the image base's folder"));
    EXPECT_THAT(e, HasSubstr("viseme 'p1': '../outside.png': a path through '..'"));
    EXPECT_THAT(e, HasSubstr("viseme 'p2': 'link.png': a link that leads out of the folder"));
    EXPECT_THAT(e, HasSubstr("folder.png: is a folder, expected a PNG image"));
}

// A link that stays inside the folder is a file of the base like any other.
TEST_F(ImageBaseFiles, ALinkInsideTheFolderIsFollowed) {
    fs::create_symlink("01.png", dir / "visemes" / "same.png");
    replaceInManifest("visemes/02.png", "visemes/same.png");
    EXPECT_NO_THROW(loadImageBase(dir, shippedTables()));
}

// A PNG header claiming a huge image is refused before anything is allocated.
TEST_F(ImageBaseFiles, AHugeImageHeaderIsRefusedBeforeDecoding) {
    // the signature, an IHDR of 30000 x 30000 RGBA, a token IDAT and IEND: a 63-byte file
    const auto chunk = [](const std::string& type, const std::string& data) {
        const std::string body = type + data;
        uint32_t crc = 0xffffffff;
        for (const char c : body) {
            crc ^= static_cast<unsigned char>(c);
            for (int k = 0; k < 8; ++k) {
                crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1)));
            }
        }
        crc ^= 0xffffffff;
        std::string out;
        for (const uint32_t v : {static_cast<uint32_t>(data.size()), crc}) {
            for (int shift = 24; shift >= 0; shift -= 8) {
                out += static_cast<char>((v >> shift) & 0xff);
            }
            if (out.size() == 4) {
                out += body;
            }
        }
        return out;
    };
    const std::string png =
        std::string("\x89PNG\r\n\x1a\n", 8) +
        chunk("IHDR", std::string("\0\0\x75\x30\0\0\x75\x30\x08\x06\0\0\0", 13)) +
        chunk("IDAT", std::string("\x78\x9c\x03\0\0\0\0\x01", 8)) + chunk("IEND", "");
    std::ofstream(dir / "face.png", std::ios::binary) << png;
    EXPECT_THAT(loadError(), HasSubstr("face.png: the PNG image is 30000x30000, larger than the "
                                       "8192 pixels a side and 40 megapixels this program reads"));
}

TEST_F(ImageBaseFiles, TooManyAnchorsAreRefused) {
    std::string names = "anchors";
    for (int i = 0; i < 65; ++i) {
        names += " A" + std::to_string(i);
    }
    const auto at = manifest.find("anchors ");
    ASSERT_NE(at, std::string::npos);
    writeManifest(std::string(manifest).replace(at, manifest.find('\n', at) - at, names));
    EXPECT_THAT(loadError(), HasSubstr("anchors: 65 names, at most 64"));
}

TEST_F(ImageBaseFiles, MissingAndUnknownFields) {
    replaceInManifest("consent ", "consnet ");
    const std::string e = loadError();
    EXPECT_THAT(e, HasSubstr("unknown field 'consnet'"));
    EXPECT_THAT(e, HasSubstr("consent: missing"));
}

TEST(ImageBaseMemory, DefaultSizeFitsIn16MB) {
    const ImageBase base = test::makeSyntheticBase(shippedTables());  // 720x960 face, 320x280 crop
    EXPECT_LE(base.memoryBytes(), 16u * 1024 * 1024);
}

}  // namespace
}  // namespace rosto::synth
