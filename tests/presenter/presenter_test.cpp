// The built-in presenter: loads like any base, its geometry follows the posture table, and it is
// reproduced byte for byte.

#include "rosto/presenter/presenter.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "rosto/core/error.hpp"
#include "rosto/presenter/contact_sheet.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "support/temp_dir.hpp"

namespace rosto::presenter {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const synth::PhoneticTables& tables() {
    static const synth::PhoneticTables t = synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return t;
}

const std::vector<Posture>& postures() {
    static const auto p =
        loadPostures(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/presenter/postures.txt", tables());
    return p;
}

// Generated once for the whole suite (drawing 36 faces takes a few seconds).
const fs::path& generated() {
    static test::TempDir dir;
    static const fs::path path = [] {
        const fs::path p = dir.path() / "presenter";
        synth::saveImageBase(makePresenter(tables(), postures()), tables(), p);
        return p;
    }();
    return path;
}

const Posture& postureOf(const std::string& viseme) {
    return postures()[*tables().findViseme(viseme)];
}

size_t indexOf(const synth::ImageBase& base, const std::string& anchor) {
    const auto at = std::find(base.anchorNames.begin(), base.anchorNames.end(), anchor);
    EXPECT_NE(at, base.anchorNames.end()) << "no anchor " << anchor;
    return at == base.anchorNames.end() ? 0 : static_cast<size_t>(at - base.anchorNames.begin());
}

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Presenter, LoadsThroughTheRenderersLoader) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    EXPECT_EQ(base.mouths.size(), 34u);
    EXPECT_EQ(base.face.width, 600);
    EXPECT_EQ(base.face.height, 800);
    EXPECT_FALSE(base.eyesClosed.pixels.empty());
    EXPECT_LE(base.memoryBytes(), 16u * 1024 * 1024);
}

TEST(Presenter, ThirtyFourDistinctImages) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    int pairs = 0;
    for (size_t a = 0; a < base.mouths.size(); ++a) {
        for (size_t b = a + 1; b < base.mouths.size(); ++b) {
            const auto& pa = postures()[a];
            const auto& pb = postures()[b];
            const bool sameParameters = pa.jaw == pb.jaw && pa.aperture == pb.aperture &&
                                        pa.width == pb.width && pa.round == pb.round &&
                                        pa.upper == pb.upper && pa.lower == pb.lower &&
                                        pa.tip == pb.tip && pa.tuck == pb.tuck;
            ASSERT_FALSE(sameParameters)
                << tables().visemes()[a].name << " and " << tables().visemes()[b].name;
            long difference = 0;
            const auto& ia = base.mouths[a].image.pixels;
            const auto& ib = base.mouths[b].image.pixels;
            for (size_t i = 0; i < ia.size(); ++i) {
                difference += std::abs(int(ia[i]) - int(ib[i]));
            }
            // at least the equivalent of 100 pixels changed by half their range
            EXPECT_GT(difference, 100 * 3 * 128)
                << tables().visemes()[a].name << " vs " << tables().visemes()[b].name;
            ++pairs;
        }
    }
    EXPECT_EQ(pairs, 34 * 33 / 2);
}

TEST(Presenter, ContextDependentPairsDiffer) {
    // <p1> (spread contexts) and <p2> (rounded contexts): same closure, different lips
    EXPECT_LT(postureOf("p2").width, postureOf("p1").width);
    EXPECT_GT(postureOf("p2").round, postureOf("p1").round);
    EXPECT_GT(postureOf("f2").round, postureOf("f1").round);
    EXPECT_GT(postureOf("s2").round, postureOf("s1").round);
    EXPECT_GT(postureOf("ʃ2").round, postureOf("ʃ1").round);
}

TEST(PresenterGeometry, LipsClosedForBilabials) {
    for (const char* v : {"p1", "p2"}) {
        const MouthGeometry g = mouthGeometry(postureOf(v));
        EXPECT_DOUBLE_EQ(g.lowerInnerY - g.upperInnerY, 0) << v;  // no lip aperture
    }
    // P1-P2 is then only the lips' own height: smaller than for any open mouth whose lower lip
    // is not tucked under the teeth (for [f v] the lower lip disappears under them)
    const auto lipSpan = [](const char* v) {
        const MouthGeometry g = mouthGeometry(postureOf(v));
        return g.lowerOuterY - g.upperOuterY;
    };
    for (const auto& viseme : tables().visemes()) {
        const Posture& p = postureOf(viseme.name);
        if (p.aperture > 0 && p.tuck == 0) {
            EXPECT_GT(lipSpan(viseme.name.c_str()), lipSpan("p1")) << viseme.name;
        }
    }
}

TEST(PresenterGeometry, MouthWidthGrowsWithTheWidthParameter) {
    Posture p = postureOf("#");
    double previous = 0;
    for (double width = 0.7; width <= 1.2; width += 0.05) {
        p.width = width;
        const MouthGeometry g = mouthGeometry(p);
        EXPECT_GT(2 * g.halfWidth, previous);
        previous = 2 * g.halfWidth;
    }
    // and in the generated anchors: P3-P4 of <i1> (spread) > <a> > <u> (rounded)
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    const auto width = [&](const char* v) {
        const auto& a = base.mouths[*tables().findViseme(v)].anchors;
        return a[3].x - a[2].x;
    };
    EXPECT_GT(width("i1"), width("a"));
    EXPECT_GT(width("a"), width("u"));
}

TEST(PresenterGeometry, OpenAHasTheLargestJawOpening) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    const double chinA = base.mouths[*tables().findViseme("a")].anchors[4].y;
    for (const auto& viseme : tables().visemes()) {
        if (viseme.name != "a") {
            EXPECT_LT(base.mouths[*tables().findViseme(viseme.name)].anchors[4].y, chinA)
                << viseme.name;
        }
    }
}

TEST(Presenter, ReproducedByteForByte) {
    test::TempDir again;
    synth::saveImageBase(makePresenter(tables(), postures()), tables(), again.path() / "p");
    size_t files = 0;
    uintmax_t bytes = 0;
    for (const auto& e : fs::recursive_directory_iterator(generated())) {
        if (!e.is_regular_file()) {
            continue;
        }
        const auto relative = fs::relative(e.path(), generated());
        EXPECT_EQ(bytesOf(e.path()), bytesOf(again.path() / "p" / relative)) << relative;
        // the presenter the build made is the same one
        EXPECT_EQ(bytesOf(e.path()), bytesOf(fs::path(ROSTO_BUILT_PRESENTER_DIR) / relative))
            << relative;
        ++files;
        bytes += e.file_size();
    }
    EXPECT_EQ(files, 34u + 4u);  // visemes, face, mask, eyes, manifest
    EXPECT_LE(bytes, 2'000'000u) << "the built-in presenter must stay within 2 MB";
}

// The kiosk draws the presenter at the size it shows it: everything scales with the face, and
// the smaller face is the same picture (compared with the full-size face averaged 2x2).
TEST(Presenter, DrawnAtHalfSizeIsTheSameFaceWithItsGeometryScaled) {
    const synth::ImageBase full = synth::loadImageBase(generated(), tables());
    const synth::ImageBase half = makePresenter(tables(), postures(), PresenterSize{0.5});
    EXPECT_TRUE(synth::validateImageBase(half, tables()).empty());
    EXPECT_EQ(half.face.width, 300);
    EXPECT_EQ(half.face.height, 400);
    EXPECT_EQ(half.cropX, full.cropX / 2);
    EXPECT_EQ(half.cropWidth(), full.cropWidth() / 2);
    EXPECT_EQ(half.eyesClosed.width, full.eyesClosed.width / 2);
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(full.mouths.size()); ++v) {
        for (size_t k = 0; k < 7; ++k) {  // P1-P5, J1, J2, in face pixels, scale with it
            const auto& a = half.mouths[v].anchors[k];
            const auto& b = full.mouths[v].anchors[k];
            // (the full base went through its manifest: 3 decimals)
            EXPECT_NEAR(a.x + half.cropX, (b.x + full.cropX) / 2, 1e-3);
            EXPECT_NEAR(a.y + half.cropY, (b.y + full.cropY) / 2, 1e-3);
        }
    }
    double difference = 0;
    for (int y = 0; y < half.face.height; ++y) {
        for (int x = 0; x < half.face.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const int mean =
                    (full.face.at(2 * x, 2 * y)[c] + full.face.at(2 * x + 1, 2 * y)[c] +
                     full.face.at(2 * x, 2 * y + 1)[c] + full.face.at(2 * x + 1, 2 * y + 1)[c] +
                     2) /
                    4;
                difference += std::abs(half.face.at(x, y)[c] - mean);
            }
        }
    }
    EXPECT_LT(difference / (half.face.width * half.face.height * 3), 2.0);
}

// The mask is what lets a key image through: everything a posture changes must lie where it is
// fully opaque, or the composited frame is not the face the posture draws (a jaw that drags the
// cheeks beyond the mask shows as a seam). Outside the mask each key image is the rest face.
TEST(Presenter, EveryPostureChangesTheFaceOnlyInsideTheMask) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(base.mouths.size()); ++v) {
        const synth::RgbaImage& key = base.mouths[v].image;
        int worst = 0, worstX = 0, worstY = 0;
        for (int y = 0; y < key.height; ++y) {
            for (int x = 0; x < key.width; ++x) {
                const int alpha = base.mask.at(x, y);
                for (int c = 0; c < 3; ++c) {
                    // what compositing leaves of the difference, in 8-bit steps
                    const int d = std::abs(key.at(x, y)[c] -
                                           base.face.at(base.cropX + x, base.cropY + y)[c]) *
                                  (255 - alpha) / 255;
                    if (d > worst) {
                        worst = d, worstX = x, worstY = y;
                    }
                }
            }
        }
        EXPECT_LE(worst, 2) << tables().visemes()[static_cast<size_t>(v)].name << " differs by "
                            << worst << " at (" << worstX << ", " << worstY << ") of the crop";
    }
}

// Each key image's alpha marks its mouth's opening (0 inside, 255 elsewhere), which the renderer
// dissolves faster than the skin: down the centre column it is 0 between I1 and I2 — the upper
// and lower lips' inner edges — and 255 beyond them; a closed mouth has none.
TEST(Presenter, KeyImagesMarkTheMouthsOpeningInTheirAlpha) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    const auto indexOf = [&](const char* name) {
        return static_cast<size_t>(
            std::find(base.anchorNames.begin(), base.anchorNames.end(), name) -
            base.anchorNames.begin());
    };
    const size_t i1 = indexOf("I1");
    const size_t i2 = indexOf("I2");
    ASSERT_LT(i2, base.anchorNames.size());
    int open = 0;
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(base.mouths.size()); ++v) {
        const synth::MouthImage& m = base.mouths[v];
        const std::string& name = tables().visemes()[static_cast<size_t>(v)].name;
        const int x = static_cast<int>(std::lround(m.anchors[i1].x));
        const double upper = m.anchors[i1].y;
        const double lower = m.anchors[i2].y;
        for (int y = 0; y < m.image.height; ++y) {
            const int a = m.image.at(x, y)[3];
            if (y < upper - 1.5 || y > lower + 1.5 || lower - upper < 2.5) {
                EXPECT_EQ(a, 255) << name << " at row " << y << ": not in its opening";
            } else if (y > upper + 1.5 && y < lower - 1.5) {
                EXPECT_EQ(a, 0) << name << " at row " << y << ": inside its opening";
            }
        }
        open += lower - upper >= 2.5;
    }
    EXPECT_GT(open, 25) << "most visemes open the mouth";
}

// The anchors come from the posture's geometry, the pixels from its drawing: the lips must be
// drawn where the anchors say. Measured down the mouth's centre column: the first lip-coloured
// pixel is the upper lip's outer edge (P1), the first not lip-coloured below it the upper lip's
// inner edge (I1: teeth, the dark of the mouth, or the line where closed lips meet).
// With its anchors, the contact sheet outlines each key image's opening in green (what an
// operator checks after a photo session); opaque key images have none to outline.
TEST(ContactSheet, OutlinesTheOpeningsTheKeyImagesMark) {
    const auto greenPixels = [](const synth::ImageBase& base) {
        test::TempDir dir;
        ContactSheetOptions options;
        options.anchors = true;
        writeContactSheet(base, tables(), dir.path() / "sheet.png", options);
        const synth::RgbaImage sheet = synth::readPngRgba(dir.path() / "sheet.png");
        long green = 0;
        for (int y = 0; y < sheet.height; ++y) {
            for (int x = 0; x < sheet.width; ++x) {
                const uint8_t* p = sheet.at(x, y);
                green += p[0] < 70 && p[1] > 160 && p[2] < 110;
            }
        }
        return green;
    };
    synth::ImageBase base = synth::loadImageBase(generated(), tables());
    EXPECT_GT(greenPixels(base), 500);
    for (auto& m : base.mouths) {
        m.image.makeOpaque();
    }
    EXPECT_EQ(greenPixels(base), 0);
}

TEST(PresenterGeometry, TheLipsAreDrawnWhereTheAnchorsSay) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    // Lips are redder than skin (R - G about 70-80 against at most 55) and not as dark as the
    // line where closed lips meet.
    const auto lip = [](const uint8_t* p) { return p[0] >= 140 && p[0] - p[1] >= 62; };
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(base.mouths.size()); ++v) {
        const auto& name = tables().visemes()[static_cast<size_t>(v)].name;
        const synth::MouthImage& m = base.mouths[v];
        const synth::Point2 p1 = m.anchors[indexOf(base, "P1")];
        const synth::Point2 i1 = m.anchors[indexOf(base, "I1")];
        const int x = static_cast<int>(std::lround(p1.x));
        int y = static_cast<int>(p1.y) - 12;
        while (y < m.image.height && !lip(m.image.at(x, y))) {
            ++y;
        }
        const int outer = y;
        while (y < m.image.height && lip(m.image.at(x, y))) {
            ++y;
        }
        const int inner = y;
        EXPECT_NEAR(outer, p1.y, 1.5) << name << ": the upper lip's outer edge";
        EXPECT_NEAR(inner, i1.y, 1.5) << name << ": the upper lip's inner edge";
        // L1-L4 half-way to the corners: the first lip pixel coming down onto the upper lip, or
        // up onto the lower one, from 12 px outside it (for [f v] the upper teeth cover the
        // lower lip there: teeth, whitish, count as the mouth's edge too)
        const auto mouth = [&](const uint8_t* p) {
            return lip(p) || (p[0] >= 170 && std::abs(p[0] - p[2]) < 30);
        };
        for (const auto& [anchor, step] :
             {std::pair{"L1", 1}, std::pair{"L2", -1}, std::pair{"L3", 1}, std::pair{"L4", -1}}) {
            const synth::Point2 q = m.anchors[indexOf(base, anchor)];
            const int column = static_cast<int>(std::lround(q.x));
            int row = static_cast<int>(std::lround(q.y)) - 12 * step;
            while (row >= 0 && row < m.image.height && !mouth(m.image.at(column, row))) {
                row += step;
            }
            EXPECT_NEAR(row, q.y, 1.5) << name << ": " << anchor << " on the outer lip contour";
        }
    }
}

// The collar stays where it is while the chin comes down to within 8 px of it: C1, C3 and C4-C9
// are on its top edge (C2 inside it, at the centre), the first collar-white pixel coming down
// from the skin above, in every key image.
TEST(PresenterGeometry, TheCollarAnchorsAreOnItsTopEdge) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    const auto collar = [](const uint8_t* p) { return p[0] >= 200 && p[2] >= 200; };
    for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(base.mouths.size()); ++v) {
        const auto& name = tables().visemes()[static_cast<size_t>(v)].name;
        const synth::MouthImage& m = base.mouths[v];
        for (const char* anchor : {"C1", "C3", "C4", "C5", "C6", "C7", "C8", "C9"}) {
            const synth::Point2 q = m.anchors[indexOf(base, anchor)];
            const int column = static_cast<int>(std::lround(q.x));
            int row = static_cast<int>(std::lround(q.y)) - 10;
            while (row < m.image.height && !collar(m.image.at(column, row))) {
                ++row;
            }
            EXPECT_NEAR(row, q.y, 1.5) << name << ": " << anchor << " on the collar's edge";
        }
    }
}

// The nose does not move with the mouth: half-way between the rest and the widest [a], the
// nostrils of the frame are the rest face's, not the two key images' warped apart and dissolved
// (which drew two pairs, 20 levels off at their edges).
TEST(Presenter, TheNostrilsStayStillThroughATransition) {
    const synth::ImageBase base = synth::loadImageBase(generated(), tables());
    synth::Renderer renderer(base);
    synth::RgbaImage frame;
    for (const auto& [from, to] :
         {std::pair{"#", "a"}, std::pair{"p1", "ɛ"}, std::pair{"u", "i1"}}) {
        renderer.renderFrame(
            synth::poseBetween(base, *tables().findViseme(from), *tables().findViseme(to), 0.5),
            frame);
        int worst = 0;
        for (const char* anchor : {"N1", "N2"}) {
            const synth::Point2 n = base.mouths[0].anchors[indexOf(base, anchor)];
            const int cx = base.cropX + static_cast<int>(std::lround(n.x));
            const int cy = base.cropY + static_cast<int>(std::lround(n.y));
            for (int y = cy - 6; y <= cy + 6; ++y) {
                for (int x = cx - 10; x <= cx + 10; ++x) {
                    for (int c = 0; c < 3; ++c) {
                        worst =
                            std::max(worst, std::abs(frame.at(x, y)[c] - base.face.at(x, y)[c]));
                    }
                }
            }
        }
        EXPECT_LE(worst, 4) << from << " > " << to << ": the nostrils moved";
    }
}

TEST(PresenterSize, FittingKeepsTheAspectAndTheFaceInside) {
    const PresenterSize s = PresenterSize::fitting(1080, 1000);
    EXPECT_LE(s.faceWidth(), 1080);
    EXPECT_LE(s.faceHeight(), 1000);
    EXPECT_GE(s.faceHeight(), 998);
    EXPECT_NEAR(static_cast<double>(s.faceWidth()) / s.faceHeight(), 0.75, 0.002);
}

TEST(Postures, BadTableNamesFileAndLine) {
    test::TempDir dir;
    const auto original = bytesOf(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/presenter/postures.txt");
    const auto write = [&](const std::string& text) {
        std::ofstream(dir.path() / "postures.txt") << text;
        try {
            loadPostures(dir.path() / "postures.txt", tables());
        } catch (const core::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    // The table with [from, to) of the line that starts with `start` replaced by `by`.
    const auto edited = [&](const std::string& start, size_t length, const std::string& by) {
        const size_t at = original.find(start);
        if (at == std::string::npos) {
            ADD_FAILURE() << "no line starting '" << start << "' in the table";
            return original;
        }
        const size_t end = length == std::string::npos ? original.find('\n', at) : at + length;
        return original.substr(0, at) + by + original.substr(end);
    };
    EXPECT_THAT(write(edited("a         1.00", 14, "a         1.70")),
                HasSubstr("postures.txt:41: jaw: expected a number from 0 to 1, found '1.70'"));
    EXPECT_THAT(write(edited("u         0.16", 1, "q")), HasSubstr("unknown viseme 'q'"));
    EXPECT_THAT(write(edited("ɔ         0.70", std::string::npos, "")),
                HasSubstr("no posture for viseme 'ɔ'"));
    EXPECT_THAT(write(original + "o 0 0 1 0 0 0 0 0\n"),
                HasSubstr("viseme 'o' already given at line"));
    EXPECT_THAT(write(original + "o 0 0 1\n"), HasSubstr("(9 fields), found 4"));
}

}  // namespace
}  // namespace rosto::presenter
