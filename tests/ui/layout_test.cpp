// The kiosk's layout on the screens terminals have: inside the screen, nothing overlapping,
// targets and text as large as the accessibility rules ask, options beside the side keys.

#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rosto::ui {
namespace {

struct Case {
    int width, height;
    double diagonalInches;  // the real size sets the density
};

double pixelsPerMm(const Case& c) {
    const double diagonalPx = std::sqrt(double(c.width) * c.width + double(c.height) * c.height);
    return diagonalPx / (c.diagonalInches * 25.4);
}

const Case kScreens[] = {
    {1080, 1920, 32},                      // portrait check-in and clinic kiosks
    {1920, 1080, 24},                      // landscape
    {1024, 768, 15},                       // 4:3 ATM screens
    {1280, 1024, 17}, {1920, 1080, 15.6},  // a small, dense display
};

std::vector<std::pair<std::string, Rect>> allRects(const Layout& l) {
    std::vector<std::pair<std::string, Rect>> all = {
        {"face", l.face},          {"captions", l.captions}, {"repeat", l.repeat},
        {"volume-", l.volumeDown}, {"volume+", l.volumeUp},  {"lip", l.lipReadingToggle}};
    if (l.entry.width > 0) {
        all.emplace_back("entry", l.entry);
    }
    for (size_t i = 0; i < l.options.size(); ++i) {
        all.emplace_back("option " + std::to_string(i + 1), l.options[i].rect);
    }
    return all;
}

TEST(Layout, EverythingInsideTheScreenAndNothingOverlaps) {
    for (const auto& c : kScreens) {
        for (int options = 0; options <= 8; ++options) {
            for (const bool entry : {false, true}) {
                for (const bool lip : {false, true}) {
                    LayoutRequest r;
                    r.screen = {c.width, c.height, pixelsPerMm(c)};
                    r.options = options;
                    r.entryField = entry;
                    r.lipReading = lip;
                    const Layout l = layOut(r);
                    const Rect screen{0, 0, c.width, c.height};
                    const auto all = allRects(l);
                    const std::string where =
                        std::to_string(c.width) + "x" + std::to_string(c.height) + " options " +
                        std::to_string(options) + (entry ? " entry" : "") + (lip ? " lip" : "");
                    ASSERT_EQ(l.options.size(), static_cast<size_t>(options)) << where;
                    for (size_t i = 0; i < all.size(); ++i) {
                        EXPECT_TRUE(screen.contains(all[i].second))
                            << where << ": " << all[i].first;
                        EXPECT_GT(all[i].second.width, 0) << where << ": " << all[i].first;
                        for (size_t j = i + 1; j < all.size(); ++j) {
                            EXPECT_FALSE(all[i].second.overlaps(all[j].second))
                                << where << ": " << all[i].first << " and " << all[j].first;
                        }
                    }
                }
            }
        }
    }
}

TEST(Layout, TargetsAndTextAreAsLargeAsTheRulesAsk) {
    for (const auto& c : kScreens) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.options = 8;
        r.entryField = true;
        const Layout l = layOut(r);
        const double ppm = pixelsPerMm(c);
        EXPECT_GE(l.minTargetPx, 9 * ppm - 0.5);
        EXPECT_GE(l.minTargetPx, 44 * ppm / (96 / 25.4) - 0.5);
        for (const auto& [name, rect] : allRects(l)) {
            if (name == "face" || name == "captions") {
                continue;
            }
            EXPECT_GE(rect.height, l.minTargetPx) << name;
            EXPECT_GE(rect.width, l.minTargetPx) << name;
        }
        // a sans-serif capital is 0.7 of the font size: 4.8 mm at least, captions larger
        EXPECT_GE(l.textFontPx * 0.7 / ppm, 4.8 - 1e-9);
        EXPECT_GT(l.captionFontPx, l.textFontPx);
        EXPECT_GE(l.captions.height, 2 * l.captionFontPx);
    }
}

TEST(Layout, OnLandscapeAndAtmScreensOptionsStandBesideTheSideKeys) {
    for (const auto& c : {kScreens[1], kScreens[2], kScreens[3]}) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.options = 8;
        const Layout l = layOut(r);
        ASSERT_EQ(l.orientation, Orientation::Landscape);
        for (int i = 0; i < 8; ++i) {
            const Button& b = l.options[static_cast<size_t>(i)];
            EXPECT_EQ(b.sideKey, "F" + std::to_string(i + 1));
            if (i < 4) {
                EXPECT_LT(b.rect.right(), l.face.x) << "F1-F4 on the left edge";
            } else {
                EXPECT_GT(b.rect.x, l.face.right()) << "F5-F8 on the right edge";
                // F5 beside F1, F6 beside F2...: the same height as its partner
                EXPECT_EQ(b.rect.y, l.options[static_cast<size_t>(i - 4)].rect.y);
            }
            if (i % 4 > 0) {
                EXPECT_GT(b.rect.y, l.options[static_cast<size_t>(i - 1)].rect.y)
                    << "top to bottom";
            }
        }
        // a slot stays where its key is, however many options there are
        r.options = 2;
        EXPECT_EQ(layOut(r).options[1].rect.y, l.options[1].rect.y);
    }
}

TEST(Layout, ThePortraitScreenStacksFaceCaptionsEntryAndOptions) {
    LayoutRequest r;
    r.screen = {1080, 1920, pixelsPerMm(kScreens[0])};
    r.options = 6;
    r.entryField = true;
    const Layout l = layOut(r);
    EXPECT_EQ(l.orientation, Orientation::Portrait);
    EXPECT_LT(l.face.bottom(), l.captions.y);
    EXPECT_LT(l.captions.bottom(), l.entry.y);
    EXPECT_LT(l.entry.bottom(), l.options.front().rect.y);
    EXPECT_LT(l.options.back().rect.bottom(), l.repeat.y);
    EXPECT_GT(l.face.height, 1920 / 4) << "the face is large";
    EXPECT_EQ(l.options.front().sideKey, "");
    // centred across the screen, the customer in front of it
    EXPECT_NEAR(l.face.x + l.face.width / 2.0, 540, 1);
    EXPECT_GT(l.face.x, 0);
}

TEST(Layout, TheFaceKeepsItsAspectAndIsNeverEnlargedBeyondTheLimit) {
    LayoutRequest r;
    r.screen = {1920, 1080, pixelsPerMm(kScreens[1])};
    r.faceWidth = 300;
    r.faceHeight = 400;
    const Layout small = layOut(r);
    EXPECT_LE(small.faceScale, 1.5 + 1e-9);
    EXPECT_NEAR(double(small.face.width) / small.face.height, 0.75, 0.01);
    r.faceWidth = 600;
    r.faceHeight = 800;
    const Layout big = layOut(r);
    EXPECT_NEAR(double(big.face.width) / big.face.height, 0.75, 0.01);
    r.lipReading = true;
    const Layout lip = layOut(r);
    EXPECT_GT(lip.captionFontPx, big.captionFontPx);
    EXPECT_GT(lip.faceScale, big.faceScale * 1.2) << "lip reading: the mouth larger";
    EXPECT_EQ(lip.faceSource.bottom(), 800) << "the chin stays in view";
    EXPECT_EQ(big.faceSource.height, 800);
    EXPECT_NEAR(double(lip.face.width) / lip.face.height,
                double(lip.faceSource.width) / lip.faceSource.height, 0.01);
}

// WCAG 2.2 (1.4.3): text at least 4.5:1 against its background, every pair the kiosk draws.
TEST(Palette, EveryTextColourStandsOutFromItsBackground) {
    EXPECT_NEAR(contrastRatio({0, 0, 0}, {255, 255, 255}), 21.0, 1e-9);
    EXPECT_NEAR(contrastRatio({0x77, 0x77, 0x77}, {255, 255, 255}), 4.48, 0.01);
    for (const auto& pair : palette::kTextPairs) {
        EXPECT_GE(contrastRatio(pair.text, pair.background), 4.5) << pair.what;
    }
}

}  // namespace
}  // namespace rosto::ui
