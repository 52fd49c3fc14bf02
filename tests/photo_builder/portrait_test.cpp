// A presenter from one portrait: the posture model on the landmarks, the build from the test
// portrait, its colours taken from the photo, and the portrait's checks.

#include "rosto/photo_builder/portrait.hpp"
#include "rosto/photo_builder/face_proportions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "build_fixture.hpp"
#include "face_geometry.hpp"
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

double lumaOf(const std::array<double, 3>& c) {
    return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

// The mean colour of a square patch of `image`, half side r, about p.
std::array<double, 3> patch(const synth::RgbaImage& image, synth::Point2 p, int r) {
    std::array<double, 3> sum{0, 0, 0};
    int n = 0;
    for (int y = int(p.y) - r; y <= int(p.y) + r; ++y) {
        for (int x = int(p.x) - r; x <= int(p.x) + r; ++x, ++n) {
            for (size_t c = 0; c < 3; ++c) {
                sum[c] += image.at(x, y)[c];
            }
        }
    }
    for (auto& v : sum) {
        v /= n;
    }
    return sum;
}

// The test portrait's eyes (80 px between their outer corners) show no white that is brighter
// than the skin, and here they are shaded further: the teeth must still not be a dark band. Of
// [a]'s opening the brightest fifth is brighter than the cheeks and nearly uncoloured, and the
// report says where the colour came from.
TEST_F(OnePortrait, TheTeethAreBrighterThanTheCheeksWhereTheEyesGiveNoWhite) {
    synth::RgbaImage photo = face->image;
    const Landmarks& f = face->points;
    for (const size_t first : {size_t(36), size_t(42)}) {
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (size_t i = first; i < first + 6; ++i) {
            x0 = std::min(x0, f[i].x), y0 = std::min(y0, f[i].y);
            x1 = std::max(x1, f[i].x), y1 = std::max(y1, f[i].y);
        }
        for (int y = int(y0) - 1; y <= int(y1) + 1; ++y) {
            for (int x = int(x0) - 1; x <= int(x1) + 1; ++x) {
                for (size_t c = 0; c < 3; ++c) {
                    photo.at(x, y)[c] = static_cast<uint8_t>(photo.at(x, y)[c] * 0.6);
                }
            }
        }
    }
    const BuildResult result = build(write(photo, "sombra.png"));
    ASSERT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    EXPECT_THAT(reportText(result.report),
                HasSubstr("WARNING  sombra.png (portrait): the eyes' whites show too little to "
                          "give the teeth their colour"));
    const auto cheek = [&](size_t jaw, size_t nostril) {
        return patch(photo, {(f[jaw].x + f[nostril].x) / 2, (f[jaw].y + f[nostril].y) / 2}, 4);
    };
    const double cheeks = (lumaOf(cheek(2, 31)) + lumaOf(cheek(14, 35))) / 2;
    const auto teeth = teethOf(result.base.mouths[size_t(*tables.findViseme("a"))]);
    const double chroma = *std::max_element(teeth.begin(), teeth.end()) -
                          *std::min_element(teeth.begin(), teeth.end());
    std::cout << "teeth " << teeth[0] << " " << teeth[1] << " " << teeth[2] << ", cheeks' luma "
              << cheeks << "\n";
    EXPECT_GT(lumaOf(teeth), 1.15 * cheeks);
    EXPECT_LT(chroma, 0.2 * lumaOf(teeth));
}

// The variance of the Laplacian of a key image's luma over its skin: away from the opening (and
// the drawn inside) by 3 px.
double skinSharpness(const synth::MouthImage& m) {
    const synth::RgbaImage& im = m.image;
    const auto luma = [&](int x, int y) {
        const uint8_t* p = im.at(x, y);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    const auto nearOpening = [&](int x, int y) {
        for (int dy = -6; dy <= 6; ++dy) {
            for (int dx = -6; dx <= 6; ++dx) {
                const int sx = std::clamp(x + dx, 0, im.width - 1);
                const int sy = std::clamp(y + dy, 0, im.height - 1);
                if (im.at(sx, sy)[3] < 255) {
                    return true;
                }
            }
        }
        return false;
    };
    double sum = 0, squares = 0;
    long n = 0;
    for (int y = 1; y + 1 < im.height; ++y) {
        for (int x = 1; x + 1 < im.width; ++x) {
            if (nearOpening(x, y)) {
                continue;
            }
            const double l =
                luma(x - 1, y) + luma(x + 1, y) + luma(x, y - 1) + luma(x, y + 1) - 4 * luma(x, y);
            sum += l, squares += l * l, ++n;
        }
    }
    return squares / double(n) - (sum / double(n)) * (sum / double(n));
}

// Warping loses the finest detail wherever it moves by a fraction of a pixel: every made viseme
// keeps at least 85 % of the rest face's sharpness on the skin of its key image (the rest
// viseme is the portrait itself: its warp moves nothing).
TEST_F(OnePortrait, EveryVisemeKeepsThePortraitsSharpness) {
    const BuildResult result = build(test::testFace("luciano.png"));
    ASSERT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    const double rest = skinSharpness(result.base.mouths[size_t(tables.restViseme())]);
    ASSERT_GT(rest, 0);
    for (size_t v = 0; v < result.base.mouths.size(); ++v) {
        const double kept = skinSharpness(result.base.mouths[v]) / rest;
        EXPECT_GE(kept, 0.85) << tables.visemes()[v].name;
        EXPECT_LE(kept, 1.5) << tables.visemes()[v].name << ": sharpened past the portrait";
    }
    EXPECT_THAT(reportText(result.report), HasSubstr("note  measures on the photo: the teeth"));
}

// A second photo of the sitting with the eyes shut is registered onto the portrait and is the
// blink: here the portrait moved 6 px right and 4 down, its eyes painted over (dlib still finds
// the face); the blink's eyes are that paint, where the portrait's eyes are.
TEST_F(OnePortrait, AnEyesClosedPhotoIsRegisteredAndIsTheBlink) {
    const Landmarks& f = face->points;
    synth::RgbaImage shut = face->image;
    const std::array<uint8_t, 3> lid = {205, 150, 130};
    const double dx = 6, dy = 4;
    synth::RgbaImage moved(shut.width, shut.height);
    for (int y = 0; y < shut.height; ++y) {
        for (int x = 0; x < shut.width; ++x) {
            const uint8_t* from = shut.at(std::clamp(x - int(dx), 0, shut.width - 1),
                                          std::clamp(y - int(dy), 0, shut.height - 1));
            std::copy(from, from + 4, moved.at(x, y));
        }
    }
    const auto eyeCentre = [&](size_t first) {
        synth::Point2 c{0, 0};
        for (size_t i = first; i < first + 6; ++i) {
            c = {c.x + f[i].x / 6, c.y + f[i].y / 6};
        }
        return c;
    };
    for (const size_t first : {size_t(36), size_t(42)}) {
        const synth::Point2 c = eyeCentre(first);
        for (int y = int(c.y) - 3; y <= int(c.y) + 3; ++y) {
            for (int x = int(c.x) - 6; x <= int(c.x) + 6; ++x) {
                std::copy(lid.begin(), lid.end(), moved.at(x + int(dx), y + int(dy)));
            }
        }
    }
    const BuildResult result =
        buildFromPortrait(write(face->image, "retrato.png"), posturesFile(), options(), detector(),
                          tables, write(moved, "olhos-fechados.png"));
    const std::string report = reportText(result.report);
    ASSERT_FALSE(result.report.failed()) << report;
    EXPECT_THAT(report, HasSubstr("olhos-fechados.png"));
    EXPECT_THAT(report, Not(HasSubstr("eyes closed (made)")));
    const synth::ImageBase& base = result.base;
    ASSERT_GT(base.eyesClosed.width, 0);
    for (const size_t first : {size_t(36), size_t(42)}) {
        // the portrait's eye centre in the base face, then in the blink's image
        const synth::Point2 c = eyeCentre(first);
        const int x = int(std::lround(c.x)) - result.report.faceX - base.eyesX;
        const int y = int(std::lround(c.y)) - result.report.faceY - base.eyesY;
        ASSERT_TRUE(x >= 0 && y >= 0 && x < base.eyesClosed.width && y < base.eyesClosed.height);
        const uint8_t* p = base.eyesClosed.at(x, y);
        for (size_t k = 0; k < 3; ++k) {
            EXPECT_NEAR(p[k], lid[k], 30) << "eye " << first << " channel " << k;
        }
    }
}

// --smile: a second photo of the sitting, smiling, measures how far the presenter smiles (hand
// points raise its corners: the measure, not the detector, is tested).
TEST_F(OnePortrait, ASmilePhotoMeasuresThePresentersSmile) {
    const double iod = geometry::eyeCentresApart(face->points);
    MarkedPoints smiling;
    for (size_t i = 0; i < smiling.size(); ++i) {
        smiling[i] = face->points[i];
    }
    for (const auto& [corner, out] : {std::pair{size_t(48), -1.0}, std::pair{size_t(54), 1.0}}) {
        smiling[corner] = synth::Point2{face->points[corner].x + out * 0.03 * iod,
                                        face->points[corner].y - 0.05 * iod};
    }
    BuildOptions o = options();
    o.handPoints["sorriso.png"] = smiling;
    const BuildResult result =
        buildFromPortrait(write(face->image, "retrato.png"), posturesFile(), o, detector(), tables,
                          {}, write(face->image, "sorriso.png"));
    ASSERT_FALSE(result.report.failed()) << reportText(result.report);
    ASSERT_TRUE(result.base.smile.has_value());
    EXPECT_NEAR(result.base.smile->out, 0.03, 0.01);
    EXPECT_NEAR(result.base.smile->up, 0.05, 0.01);
    EXPECT_THAT(reportText(result.report), HasSubstr("sorriso.png (smile): the smile"));
    EXPECT_GT(result.base.eyesClosed.width, 0) << "the made blink is still there";
}

// A smile: past 0.04 eye distances of the corners above the lips' middle it is taken out of
// every viseme (the rest viseme's corners lie lower than the portrait's) and warned of; past
// 0.09 the portrait is refused. The corners are raised by hand points (the check, not the
// detector, is tested).
TEST_F(OnePortrait, ASmileIsTakenOutOrRefused) {
    const Landmarks& f = face->points;
    const double iod = std::hypot(f[45].x - f[36].x, f[45].y - f[36].y);
    const auto smiling = [&](double raise) {
        BuildOptions o = options();
        MarkedPoints marked;
        for (size_t i = 0; i < f.size(); ++i) {
            const double u = std::min(
                1.0, std::abs(f[i].x - (f[48].x + f[54].x) / 2) / ((f[54].x - f[48].x) / 2));
            marked[i] = i >= 48 ? synth::Point2{f[i].x, f[i].y - raise * iod * u * u} : f[i];
        }
        o.handPoints["sorriso.png"] = marked;
        return build(write(face->image, "sorriso.png"), o);
    };
    const BuildResult slight = smiling(0.10);
    const std::string said = reportText(slight.report);
    ASSERT_FALSE(slight.report.failed()) << said;
    EXPECT_THAT(said, HasSubstr("WARNING  sorriso.png (portrait): the mouth smiles a little"));
    // P3 and P4, the corners, in the rest viseme: brought down towards neutral
    const synth::ImageBase& b = slight.base;
    const auto& rest = b.mouths[size_t(tables.restViseme())].anchors;
    const double restCorners = (rest[2].y + rest[3].y) / 2 + b.cropY + slight.report.faceY;
    const double givenCorners = (f[48].y + f[54].y) / 2 - 0.10 * iod;
    EXPECT_GT(restCorners, givenCorners + 0.03 * iod);

    const std::string broad = reportText(smiling(0.16).report);
    EXPECT_THAT(broad, HasSubstr("ERROR  sorriso.png (portrait): the mouth smiles"));
}

// The jaw drops into what is below the chin: a portrait cut 3 px under it is refused, one cut
// 10 px under it (the jaw drops 9 for [a]) warned of.
TEST_F(OnePortrait, APortraitCutAtTheChinIsRefusedOrWarned) {
    const int chin = int(std::lround(face->points[8].y));
    const auto cut = [&](int below) {
        return synth::cropOf(face->image, 0, 0, face->image.width, chin + below + 1);
    };
    EXPECT_THAT(reportText(build(write(cut(3), "curta.png")).report),
                HasSubstr("ERROR  curta.png (portrait): the photo ends 3 px below the chin"));
    const std::string near = reportText(build(write(cut(10), "justa.png")).report);
    EXPECT_THAT(near, HasSubstr("WARNING  justa.png (portrait): the photo ends 10 px below"));
    EXPECT_THAT(near, Not(HasSubstr("ERROR")));
}

TEST_F(OnePortrait, RefusesWithoutConsent) {
    BuildOptions o = options();
    o.consent = "  ";
    EXPECT_THROW(build(test::testFace("luciano.png"), o), core::InputError);
}

}  // namespace
}  // namespace rosto::photo_builder
