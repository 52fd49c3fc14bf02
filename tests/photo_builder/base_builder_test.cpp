// The presenter builder end to end, on photo sessions made from the shared test portrait: its
// mouth moved into each viseme's shape, the head moved a little between shots.

#include "rosto/photo_builder/base_builder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "rosto/core/error.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/ui/photo.hpp"
#include "support/exif.hpp"
#include "support/photo_session.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const LandmarkDetector& detector() {
    static const LandmarkDetector d;
    return d;
}

const synth::ImageBase& presenterShapes() {
    static const synth::ImageBase b =
        synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, test::shippedTables());
    return b;
}

struct Portrait {
    synth::RgbaImage image;
    Landmarks points{};
};

std::optional<Portrait> portrait() {
    const auto file = test::sharedFace("luciano.png");
    if (!file) {
        return std::nullopt;
    }
    Portrait p;
    p.image = ui::loadPhoto(*file).image;
    const auto faces = detector().detect(p.image);
    if (faces.empty()) {
        return std::nullopt;
    }
    p.points = faces[0].points;
    return p;
}

BuildOptions options() {
    BuildOptions o;
    o.name = "Luciano (test)";
    o.consent = "Test portrait, CC0 1.0 (MAX-Facial-Recognizer assets); for tests only";
    o.source = "tests/photo_builder";
    o.expectedShapes = &presenterShapes();
    return o;
}

// Every finding of one severity, one per line, "file: text".
std::string findings(const BuildReport& r, Severity s) {
    std::string out;
    for (const auto& f : r.general) {
        if (f.severity == s) {
            out += "(general): " + f.text + "\n";
        }
    }
    for (const auto& p : r.photos) {
        for (const auto& f : p.findings) {
            if (f.severity == s) {
                out += p.file + ": " + f.text + "\n";
            }
        }
    }
    return out;
}

TEST(BuildBase, ASessionFromOneFaceBuildsABaseThatLoadsAndSpeaks) {
    const auto face = portrait();
    if (!face) {
        GTEST_SKIP() << test::kNoSharedFace;
    }
    const auto& tables = test::shippedTables();
    test::TempDir dir;
    test::writeSession(face->image, face->points, presenterShapes(), tables, dir.path() / "fotos");
    const BuildResult result =
        buildBase(readSession(dir.path() / "fotos", tables), options(), detector(), tables);
    std::cout << reportText(result.report);
    const BuildReport& r = result.report;
    ASSERT_FALSE(r.failed()) << findings(r, Severity::Error);
    EXPECT_EQ(findings(r, Severity::Warning), "") << "a clean session has nothing to look at";
    ASSERT_EQ(r.photos.size(), 35u);
    EXPECT_EQ(r.photos[0].file, "base.png");
    EXPECT_EQ(r.photos[1].file, "01.png");
    EXPECT_EQ(r.photos[1].role, "01 <#>");
    EXPECT_EQ(r.photos[34].role, "34 <o>");
    for (size_t i = 1; i < r.photos.size(); ++i) {
        EXPECT_TRUE(r.photos[i].registered) << r.photos[i].file;
        EXPECT_LT(r.photos[i].residualMaxPx, 2.0) << r.photos[i].file;
        EXPECT_EQ(r.photos[i].faces, 1) << r.photos[i].file;
        for (const double g : r.photos[i].gain) {
            EXPECT_NEAR(g, 1.0, 0.05) << r.photos[i].file << ": the same light in every photo";
        }
    }

    // Written, it loads like any base and the renderer speaks with it.
    writeBuild(result, tables, dir.path() / "luciano", false);
    const synth::ImageBase base = synth::loadImageBase(dir.path() / "luciano", tables);
    EXPECT_EQ(base.consent, options().consent);
    EXPECT_EQ(base.anchorNames.size(), 21u);
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "contact-sheet.png"));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "report.txt"));
    std::ifstream html(dir.path() / "luciano" / "report.html");
    const std::string page((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    EXPECT_THAT(page, HasSubstr(options().consent));
    EXPECT_THAT(page, HasSubstr("data:image/jpeg;base64,"));

    // The closed mouth of <p1> and the open one of <a> differ where the mouth is, and the base
    // face outside the mask is the same in both frames.
    synth::Renderer renderer(base);
    synth::RgbaImage closed, open;
    const auto p1 = *tables.findViseme("p1");
    const auto a = *tables.findViseme("a");
    renderer.renderFrame({p1, p1, 0, base.mouths[p1].anchors}, closed);
    renderer.renderFrame({a, a, 0, base.mouths[a].anchors}, open);
    long changed = 0, changedOutside = 0;
    for (int y = 0; y < base.face.height; ++y) {
        for (int x = 0; x < base.face.width; ++x) {
            const bool differs = std::abs(closed.at(x, y)[0] - open.at(x, y)[0]) > 24;
            const bool inCrop = x >= base.cropX && y >= base.cropY &&
                                x < base.cropX + base.cropWidth() &&
                                y < base.cropY + base.cropHeight();
            changed += differs;
            changedOutside += differs && !inCrop;
        }
    }
    EXPECT_GT(changed, 200) << "the mouth moves";
    EXPECT_EQ(changedOutside, 0);
}

// One photo mislabelled (<p1> and <a> swapped), one without a face, one a phone's portrait stored
// sideways with its EXIF tag: each gets its line, and the build is refused for the face.
TEST(BuildBase, ABadSessionGetsTheRightReportLines) {
    const auto face = portrait();
    if (!face) {
        GTEST_SKIP() << test::kNoSharedFace;
    }
    const auto& tables = test::shippedTables();
    test::TempDir dir;
    const auto photos = dir.path() / "fotos";
    const auto p1 = *tables.findViseme("p1");
    const auto a = *tables.findViseme("a");
    test::writeSession(
        face->image, face->points, presenterShapes(), tables, photos,
        [&](synth::VisemeId v, synth::RgbaImage& photo) {
            if (v == p1 || v == a) {  // each gets the other's mouth
                photo = test::withMouthOf(face->image, face->points, presenterShapes(),
                                          v == p1 ? a : p1, tables.restViseme());
            } else if (tables.visemes()[v].index == 12) {  // the lens cap on
                for (size_t i = 0; i < photo.pixels.size(); ++i) {
                    photo.pixels[i] = i % 4 == 3 ? 255 : static_cast<uint8_t>(40 + i % 7);
                }
            }
        });
    // 10: as a phone stores a portrait: turned a quarter to the left, with tag 6 to turn it back.
    const synth::RgbaImage upright = synth::readPngRgba(photos / "10.png");
    std::filesystem::remove(photos / "10.png");
    std::ofstream(photos / "10.jpg", std::ios::binary)
        << test::withExifOrientation(ui::encodeJpeg(ui::uprightByExif(upright, 8), 95), 6);

    const BuildResult result =
        buildBase(readSession(photos, tables), options(), detector(), tables);
    const std::string report = reportText(result.report);
    std::cout << report;
    EXPECT_TRUE(result.report.failed());
    EXPECT_TRUE(result.base.mouths.empty()) << "no base from a failed build";
    EXPECT_THAT(report, HasSubstr("ERROR  12.png (12 <l3>): no face found"));
    EXPECT_THAT(report, HasSubstr("note  10.jpg (10 <l1>): EXIF orientation 6: turned upright"));
    EXPECT_THAT(report,
                HasSubstr("WARNING  02.png (02 <p1>): the mouth does not have the shape of <p1>"));
    EXPECT_THAT(report,
                HasSubstr("WARNING  26.png (26 <a>): the mouth does not have the shape of <a>"));
    EXPECT_EQ(result.report.count(Severity::Error), 1);
    const PhotoReport& turned = result.report.photos[10];
    EXPECT_EQ(turned.file, "10.jpg");
    EXPECT_EQ(turned.exifOrientation, 6);
    EXPECT_TRUE(turned.registered) << "upright, the face is found and registered";
    EXPECT_LT(turned.residualMaxPx, 2.0);
    EXPECT_EQ(turned.width, 400);
    // Nothing else is suspected: the only warnings are the swapped pair's.
    EXPECT_EQ(result.report.count(Severity::Warning), 2)
        << findings(result.report, Severity::Warning);
}

}  // namespace
}  // namespace rosto::photo_builder
