// A presenter from one portrait: the posture model on the landmarks, the build from the test
// portrait, its colours taken from the photo, and the portrait's checks.

#include "rosto/photo_builder/portrait.hpp"
#include "rosto/photo_builder/face_proportions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "build_fixture.hpp"
#include "portrait_geometry.hpp"
#include "portrait_mouth.hpp"
#include "rosto/core/error.hpp"
#include "rosto/presenter/postures.hpp"
#include "rosto/synth/png_io.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::filesystem::path posturesFile() {
    return std::filesystem::path(ROSTO_SOURCE_CONFIG_DIR) / "presenter" / "postures.txt";
}

// A closed mouth 2w wide about (cx, y), lips 10 and 12 px high, the chin 60 below, scaled by k.
Landmarks handMadeFace(double k) {
    Landmarks f{};
    for (size_t i = 0; i < f.size(); ++i) {
        f[i] = {k * (50 + 3.0 * static_cast<double>(i)),
                k * 100};  // eyes, brows, nose: out of the way
    }
    const double cx = 200 * k, y = 300 * k, w = 40 * k;
    for (size_t i = 48; i <= 54; ++i) {  // outer upper lip, corner to corner
        const double u = (static_cast<double>(i) - 51) / 3;
        f[i] = {cx + u * w, y - (i == 48 || i == 54 ? 0 : 10 * k)};
    }
    for (size_t i = 55; i <= 59; ++i) {  // outer lower lip, right to left
        const double u = (57 - static_cast<double>(i)) / 3;
        f[i] = {cx + u * w, y + 12 * k};
    }
    f[60] = {cx - w * 0.9, y}, f[64] = {cx + w * 0.9, y};
    for (size_t i = 61; i <= 63; ++i) {
        f[i] = {cx + (static_cast<double>(i) - 62) * w / 3, y};
    }
    for (size_t i = 65; i <= 67; ++i) {
        f[i] = {cx + (66 - static_cast<double>(i)) * w / 3, y};
    }
    for (size_t i = 3; i <= 13; ++i) {
        f[i] = {cx + (static_cast<double>(i) - 8) * 18 * k,
                y + 60 * k - std::abs(double(i) - 8) * 8 * k};
    }
    f[36] = {cx - 60 * k, 200 * k}, f[45] = {cx + 60 * k, 200 * k};
    return f;
}

// A posture moves the contour points where the table says, in this face's mouth widths: [a]
// opens the lips by 44 design px and drops the chin by 24 (the presenter's mouth is 128 px wide),
// widens the mouth 5 %; the same at any scale of the face.
TEST(PortraitGeometry, APostureMovesTheLipsWhereTheTableSaysAtAnyScale) {
    const auto& tables = test::shippedTables();
    const auto postures = presenter::loadPostures(posturesFile(), tables);
    const auto& rest = postures[size_t(tables.restViseme())];
    const auto& a = postures[size_t(*tables.findViseme("a"))];
    const auto& u = postures[size_t(*tables.findViseme("u"))];
    for (const double k : {1.0, 2.5}) {
        const Landmarks f = handMadeFace(k);
        const double s = 40 * k / 64;  // portrait px per design px
        const Landmarks open = portrait::posed(f, a, rest);
        EXPECT_NEAR(open[66].y - open[62].y, 44 * s * (a.aperture - rest.aperture), 0.02 * k) << k;
        EXPECT_NEAR(open[8].y - f[8].y, 24 * s * (a.jaw - rest.jaw), 1e-9) << k;
        EXPECT_NEAR(open[54].x - open[48].x, (f[54].x - f[48].x) * a.width / rest.width, 1e-9);
        EXPECT_NEAR(open[48].y - f[48].y, 4 * s * (a.jaw - rest.jaw), 1e-9) << "the corners drop";
        const Landmarks rounded = portrait::posed(f, u, rest);
        EXPECT_NEAR(rounded[54].x - rounded[48].x, (f[54].x - f[48].x) * u.width / rest.width,
                    1e-9);
        EXPECT_GT(rounded[66].y - rounded[62].y, 0);
        const Landmarks same = portrait::posed(f, rest, rest);
        for (size_t i = 0; i < f.size(); ++i) {
            EXPECT_NEAR(same[i].x, f[i].x, 1e-9) << i;
            EXPECT_NEAR(same[i].y, f[i].y, 1e-9) << i;
        }
        EXPECT_EQ(open[30].x, f[30].x) << "the nose does not move";
        EXPECT_EQ(open[2].y, f[2].y) << "nor the jaw's upper end";
    }
}

class OnePortrait : public BuildBase {
  protected:
    std::filesystem::path write(const synth::RgbaImage& image,
                                const std::string& name = "retrato.png") const {
        std::filesystem::create_directories(dir.path());
        synth::writePng(dir.path() / name, image);
        return dir.path() / name;
    }
    BuildResult build(const std::filesystem::path& file, BuildOptions o = options()) const {
        return buildFromPortrait(file, posturesFile(), o, detector(), tables);
    }
};

synth::RgbaImage tinted(const synth::RgbaImage& image, double r, double g, double b) {
    synth::RgbaImage out = image;
    for (size_t i = 0; i < out.pixels.size(); i += 4) {
        const double k[3] = {r, g, b};
        for (size_t c = 0; c < 3; ++c) {
            out.pixels[i + c] =
                static_cast<uint8_t>(std::min(255.0, std::round(out.pixels[i + c] * k[c])));
        }
    }
    return out;
}

// The 400x400 portrait twice, side by side, overlapping: a picture with two faces.
synth::RgbaImage twoFaces(const synth::RgbaImage& photo) {
    synth::RgbaImage two(760, 400);
    for (int y = 0; y < 400; ++y) {
        for (int x = 0; x < 760; ++x) {
            const uint8_t* from = x < 400 ? photo.at(x, y) : photo.at(x - 360, y);
            std::copy(from, from + 4, two.at(x, y));
        }
    }
    return two;
}

// The mean colour of the brightest fifth of a key image's opening: the teeth.
std::array<double, 3> teethOf(const synth::MouthImage& m) {
    std::vector<std::array<double, 3>> open;
    for (int y = 0; y < m.image.height; ++y) {
        for (int x = 0; x < m.image.width; ++x) {
            const uint8_t* p = m.image.at(x, y);
            if (p[3] < 64) {
                open.push_back({double(p[0]), double(p[1]), double(p[2])});
            }
        }
    }
    std::sort(open.begin(), open.end(),
              [](const auto& a, const auto& b) { return a[0] + a[1] + a[2] > b[0] + b[1] + b[2]; });
    std::array<double, 3> mean{0, 0, 0};
    const size_t n = std::max<size_t>(1, open.size() / 5);
    for (size_t i = 0; i < n && i < open.size(); ++i) {
        for (size_t c = 0; c < 3; ++c) {
            mean[c] += open[i][c] / double(n);
        }
    }
    return mean;
}

// The test portrait gives a whole base: 34 visemes, the blink, one that loads; [a]'s mouth open
// wider than [p1]'s (its key image's opening), and dlib, which did not make it, sees it so.
TEST_F(OnePortrait, OnePortraitGivesABaseThatLoads) {
    const BuildResult result = build(test::testFace("luciano.png"));
    const std::string report = reportText(result.report);
    std::cout << report;
    ASSERT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    EXPECT_THAT(report, HasSubstr("WARNING  luciano.png (portrait): the face is small (80 px"));
    EXPECT_EQ(result.base.mouths.size(), 34u);
    EXPECT_GT(result.base.eyesClosed.width, 0);
    const auto out = dir.path() / "base";
    writeBuild(result, tables, out, false);
    const synth::ImageBase loaded = synth::loadImageBase(out, tables);
    EXPECT_EQ(loaded.mouths.size(), 34u);
    const auto opening = [&](const char* viseme) {
        const auto& m = loaded.mouths[size_t(*tables.findViseme(viseme))].image;
        long n = 0;
        for (size_t i = 3; i < m.pixels.size(); i += 4) {
            n += m.pixels[i] < 128;
        }
        return n;
    };
    // [p1] closes no more than the portrait's own lips; [a] opens many times wider
    EXPECT_LE(opening("p1"), opening("#") + 10);
    EXPECT_GT(opening("a"), 5 * opening("#") + 150);
    const BaseFaces faces = facesOf(loaded);
    const auto a = detector().detect(faces.visemes[size_t(*tables.findViseme("a"))]);
    const auto p1 = detector().detect(faces.visemes[size_t(*tables.findViseme("p1"))]);
    ASSERT_FALSE(a.empty());
    ASSERT_FALSE(p1.empty());
    EXPECT_GT(a[0].points[57].y - a[0].points[51].y, p1[0].points[57].y - p1[0].points[51].y + 5);
}

// The teeth take the portrait's white balance: a portrait tinted warm gives warmer teeth than
// the same portrait tinted cold.
TEST_F(OnePortrait, TheTeethAreTintedAsThePortraitIs) {
    const synth::RgbaImage photo = ui::loadPhoto(test::testFace("luciano.png")).image;
    const BuildResult warm = build(write(tinted(photo, 1.08, 1.0, 0.82), "quente.png"));
    const BuildResult cold = build(write(tinted(photo, 0.84, 1.0, 1.10), "frio.png"));
    ASSERT_FALSE(warm.report.failed()) << findings(warm.report, Severity::Error);
    ASSERT_FALSE(cold.report.failed()) << findings(cold.report, Severity::Error);
    const size_t i1 = size_t(*tables.findViseme("a"));
    const auto w = teethOf(warm.base.mouths[i1]), c = teethOf(cold.base.mouths[i1]);
    std::cout << "warm teeth " << w[0] << " " << w[1] << " " << w[2] << ", cold " << c[0] << " "
              << c[1] << " " << c[2] << "\n";
    EXPECT_GT(w[0] / w[2], 1.15 * (c[0] / c[2]));
}

// One bad portrait each: tilted past 15° (an error) and by about 11° (a warning; the test
// portrait leans 4° the other way), turned, the mouth open, underexposed, two faces, the mouth
// open, two faces; and a large face without the small-face warning.
TEST_F(OnePortrait, EachBadPortraitIsNamed) {
    const synth::RgbaImage photo = ui::loadPhoto(test::testFace("luciano.png")).image;
    const auto rotated = [&](double degrees) {
        const double a = degrees * M_PI / 180;
        // about the picture's centre
        return test::transformed(
            photo,
            test::Similarity{degrees, 1, 200 - 200 * std::cos(a) + 200 * std::sin(a),
                             200 - 200 * std::sin(a) - 200 * std::cos(a)},
            400, 400);
    };
    const std::string tilted = reportText(build(write(rotated(24), "inclinado.png")).report);
    EXPECT_THAT(tilted, HasSubstr("ERROR  inclinado.png (portrait): the face is not frontal"));
    const std::string leaning = reportText(build(write(rotated(15), "torto.png")).report);
    EXPECT_THAT(leaning, HasSubstr("WARNING  torto.png (portrait): the face is not frontal"));
    EXPECT_THAT(leaning, Not(HasSubstr("ERROR  torto.png")));

    // the mouth open, as its points say (the check, not the detector, is tested)
    BuildOptions open = options();
    MarkedPoints marked;
    for (size_t i = 0; i < face->points.size(); ++i) {
        marked[i] = face->points[i];
    }
    for (const size_t i : {65, 66, 67}) {
        marked[i] = synth::Point2{face->points[i].x, face->points[i].y + 12};
    }
    open.handPoints["aberta.png"] = marked;
    const std::string opened = reportText(build(write(photo, "aberta.png"), open).report);
    EXPECT_THAT(opened, HasSubstr("ERROR  aberta.png (portrait): the mouth is open"));

    // turned: the nose's points moved towards one side of the jaw, as a head turned 20-odd
    // degrees has them (hand points: a photo cannot be turned in 2-D)
    BuildOptions turned = options();
    MarkedPoints aside = marked;
    for (size_t i = 0; i < 68; ++i) {
        aside[i] = face->points[i];
    }
    const double shift = 0.22 * (face->points[16].x - face->points[0].x);
    for (size_t i = 27; i <= 35; ++i) {
        aside[i] = synth::Point2{face->points[i].x + shift, face->points[i].y};
    }
    turned.handPoints["virado.png"] = aside;
    EXPECT_THAT(reportText(build(write(photo, "virado.png"), turned).report),
                HasSubstr("ERROR  virado.png (portrait): the face is not frontal (yaw"));

    // the skin nearly black: underexposed by four stops
    EXPECT_THAT(
        reportText(build(write(tinted(photo, 0.0625, 0.0625, 0.0625), "escuro.png")).report),
        HasSubstr("ERROR  escuro.png (portrait): the skin is nearly black"));

    const synth::RgbaImage two = twoFaces(photo);
    EXPECT_THAT(reportText(build(write(two, "dois.png")).report),
                HasSubstr("WARNING  dois.png (portrait): 2 faces; the largest is used"));

    const synth::RgbaImage large =
        test::transformed(photo, test::Similarity{0, 3.3, 0, 0}, 1320, 1320);
    const std::string big = reportText(build(write(large, "grande.png")).report);
    EXPECT_THAT(big, Not(HasSubstr("the face is small")));
    EXPECT_THAT(big, Not(HasSubstr("ERROR")));
}

// All 68 points given (--points: by hand, or from a model the operator is licensed for): dlib
// is not run on the portrait nor on what was made from it. Seen in the report: a picture with
// two faces gives no "2 faces" (the detector never looked), and the review says why it is absent.
TEST_F(OnePortrait, AllPointsGivenKeepTheModelAway) {
    const synth::RgbaImage photo = ui::loadPhoto(test::testFace("luciano.png")).image;
    const synth::RgbaImage two = twoFaces(photo);
    BuildOptions o = options();
    for (size_t i = 0; i < face->points.size(); ++i) {
        o.handPoints["dois.png"][i] = face->points[i];
    }
    const BuildResult result = build(write(two, "dois.png"), o);
    const std::string report = reportText(result.report);
    EXPECT_FALSE(result.report.failed()) << report;
    EXPECT_THAT(report, Not(HasSubstr("2 faces")));
    EXPECT_THAT(report, HasSubstr("note  the made visemes are not looked at by dlib"));
    EXPECT_THAT(report, Not(HasSubstr("dlib on the made")));
    EXPECT_EQ(result.report.photos[0].faces, 0);
}

TEST_F(OnePortrait, RefusesWithoutConsent) {
    BuildOptions o = options();
    o.consent = "  ";
    EXPECT_THROW(build(test::testFace("luciano.png"), o), core::InputError);
}

}  // namespace
}  // namespace rosto::photo_builder
