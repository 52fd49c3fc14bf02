// The kiosk's layout on the screens terminals have: inside the screen, nothing overlapping,
// targets and text as large as the accessibility rules ask, options beside the side keys.

#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
        {"volume-", l.volumeDown}, {"volume+", l.volumeUp},  {"lip", l.lipReadingToggle},
        {"header", l.header}};
    if (!l.entry.empty()) {
        all.emplace_back("entry", l.entry);
    }
    if (!l.notice.empty()) {
        all.emplace_back("notice", l.notice);
    }
    for (size_t i = 0; i < l.options.size(); ++i) {
        all.emplace_back("option " + std::to_string(i + 1), l.options[i]);
    }
    for (size_t i = 0; i < l.keys.size(); ++i) {
        all.emplace_back(
            "key " + std::to_string(i) + " '" + std::string(1, l.keys[i].character) + "'",
            l.keys[i].rect);
    }
    return all;
}

// Every panel a screen shows: options 0 to 8, the keypad, the keyboard.
std::vector<LayoutRequest> everyPanel(const Case& c, bool lip) {
    std::vector<LayoutRequest> all;
    for (int options = 0; options <= 8; ++options) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.options = options;
        r.lipReading = lip;
        all.push_back(r);
    }
    for (const Panel p : {Panel::Keypad, Panel::Keyboard}) {
        LayoutRequest r = all.front();
        r.panel = p;
        all.push_back(r);
    }
    return all;
}

std::string nameOf(const LayoutRequest& r) {
    return std::to_string(r.screen.width) + "x" + std::to_string(r.screen.height) +
           (r.panel == Panel::Keypad     ? " keypad"
            : r.panel == Panel::Keyboard ? " keyboard"
                                         : " options " + std::to_string(r.options)) +
           (r.lipReading ? " lip" : "");
}

TEST(Layout, EverythingInsideTheScreenAndNothingOverlaps) {
    for (const auto& c : kScreens) {
        for (const bool lip : {false, true}) {
            for (const LayoutRequest& r : everyPanel(c, lip)) {
                const Layout l = layOut(r);
                const Rect screen{0, 0, c.width, c.height};
                const auto all = allRects(l);
                const std::string where = nameOf(r);
                ASSERT_EQ(l.options.size(),
                          static_cast<size_t>(r.panel == Panel::Options ? r.options : 0))
                    << where;
                ASSERT_EQ(l.keys.size(), r.panel == Panel::Keypad     ? 13u
                                         : r.panel == Panel::Keyboard ? 39u
                                                                      : 0u)
                    << where;
                for (size_t i = 0; i < all.size(); ++i) {
                    EXPECT_TRUE(screen.contains(all[i].second)) << where << ": " << all[i].first;
                    EXPECT_GT(all[i].second.width, 0) << where << ": " << all[i].first;
                    const bool inPanel = all[i].first.rfind("option", 0) == 0 ||
                                         all[i].first.rfind("key", 0) == 0 ||
                                         all[i].first == "entry" || all[i].first == "notice";
                    if (inPanel) {
                        EXPECT_TRUE(l.panel.contains(all[i].second))
                            << where << ": " << all[i].first << " outside the panel";
                    }
                    for (size_t j = i + 1; j < all.size(); ++j) {
                        EXPECT_FALSE(all[i].second.overlaps(all[j].second))
                            << where << ": " << all[i].first << " and " << all[j].first;
                    }
                }
            }
        }
    }
}

// An attendant who jumps from place to place is not one: the face has one place and size
// for a screen, whatever the panel shows.
TEST(Layout, TheFaceStaysPutWhateverThePanelShows) {
    for (const auto& c : kScreens) {
        for (const bool lip : {false, true}) {
            const auto all = everyPanel(c, lip);
            const Layout first = layOut(all.front());
            for (const LayoutRequest& r : all) {
                const Layout l = layOut(r);
                EXPECT_EQ(l.face.x, first.face.x) << nameOf(r);
                EXPECT_EQ(l.face.y, first.face.y) << nameOf(r);
                EXPECT_EQ(l.face.width, first.face.width) << nameOf(r);
                EXPECT_EQ(l.face.height, first.face.height) << nameOf(r);
                EXPECT_EQ(l.captions.y, first.captions.y) << nameOf(r);
            }
        }
    }
}

TEST(Layout, TargetsKeysAndTextAreAsLargeAsTheRulesAsk) {
    for (const auto& c : kScreens) {
        const double ppm = pixelsPerMm(c);
        for (const LayoutRequest& r : everyPanel(c, false)) {
            const Layout l = layOut(r);
            const std::string where = nameOf(r);
            EXPECT_GE(l.minTargetPx, 9 * ppm - 0.5);
            EXPECT_GE(l.minTargetPx, 44 * ppm / (96 / 25.4) - 0.5);
            EXPECT_GE(l.minKeyPx, 12 * ppm);
            EXPECT_GE(l.minKeyGapPx, 2 * ppm);
            for (const auto& [name, rect] : allRects(l)) {
                if (name == "face" || name == "captions" || name == "notice" || name == "header") {
                    continue;
                }
                EXPECT_GE(rect.height, l.minTargetPx) << where << ": " << name;
                EXPECT_GE(rect.width, l.minTargetPx) << where << ": " << name;
            }
            // keys at least 12 mm, at least 2 mm apart from every other key
            for (size_t i = 0; i < l.keys.size(); ++i) {
                const Rect& a = l.keys[i].rect;
                EXPECT_GE(a.width, l.minKeyPx) << where << ": key " << i;
                EXPECT_GE(a.height, l.minKeyPx) << where << ": key " << i;
                for (size_t j = i + 1; j < l.keys.size(); ++j) {
                    const Rect& b = l.keys[j].rect;
                    const int apartX = std::max(b.x - a.right(), a.x - b.right());
                    const int apartY = std::max(b.y - a.bottom(), a.y - b.bottom());
                    EXPECT_GE(std::max(apartX, apartY), l.minKeyGapPx)
                        << where << ": keys " << i << " and " << j;
                }
            }
            // every button at least 12 mm, and 5 mm from any target of another action: the
            // options from each other and from the attendant's buttons, those from each other
            // (a pad's keys are one control, 2 mm apart as above)
            std::vector<std::pair<std::string, Rect>> targets;
            for (const auto& [name, rect] : allRects(l)) {
                const bool target = name.rfind("option", 0) == 0 || name == "repeat" ||
                                    name == "volume-" || name == "volume+" || name == "lip";
                if (target) {
                    targets.emplace_back(name, rect);
                }
            }
            if (!l.keys.empty()) {
                Rect pad = l.keys.front().rect;
                for (const auto& k : l.keys) {
                    const int x = std::min(pad.x, k.rect.x), y = std::min(pad.y, k.rect.y);
                    pad = {x, y, std::max(pad.right(), k.rect.right()) - x,
                           std::max(pad.bottom(), k.rect.bottom()) - y};
                }
                targets.emplace_back("keypad", pad);
            }
            for (size_t i = 0; i < targets.size(); ++i) {
                const Rect& a = targets[i].second;
                if (targets[i].first != "keypad") {
                    EXPECT_GE(a.height, std::ceil(12 * ppm)) << where << ": " << targets[i].first;
                }
                for (size_t j = i + 1; j < targets.size(); ++j) {
                    const Rect& b = targets[j].second;
                    const int apartX = std::max(b.x - a.right(), a.x - b.right());
                    const int apartY = std::max(b.y - a.bottom(), a.y - b.bottom());
                    EXPECT_GE(std::max(apartX, apartY), 5 * ppm - 0.5)
                        << where << ": " << targets[i].first << " and " << targets[j].first;
                }
            }
            // a sans-serif capital is 0.7 of the font size: 4.8 mm at least, captions larger
            EXPECT_GE(l.textFontPx * 0.7 / ppm, 4.8 - 1e-9);
            EXPECT_GT(l.captionFontPx, l.textFontPx);
            EXPECT_GE(l.captions.height, 2 * l.captionFontPx);
        }
    }
}

const KeyButton& keyOf(const Layout& l, KeyRole role, char c = 0) {
    for (const auto& k : l.keys) {
        if (k.role == role && k.character == c) {
            return k;
        }
    }
    static const KeyButton none;
    ADD_FAILURE() << "no key '" << c << "'";
    return none;
}

bool beside(const Rect& left, const Rect& right) {
    return left.right() < right.x && left.y == right.y;
}

TEST(Layout, TheKeypadHasAPinPadsOrder) {
    for (const auto& c : kScreens) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.panel = Panel::Keypad;
        const Layout l = layOut(r);
        const auto digit = [&](char d) { return keyOf(l, KeyRole::Character, d).rect; };
        // 1-2-3 on top, as on a telephone, not a calculator's 7-8-9
        EXPECT_TRUE(beside(digit('1'), digit('2')));
        EXPECT_TRUE(beside(digit('2'), digit('3')));
        EXPECT_LT(digit('1').y, digit('4').y);
        EXPECT_LT(digit('4').y, digit('7').y);
        EXPECT_EQ(digit('0').x, digit('8').x) << "0 under 8";
        EXPECT_GT(digit('0').y, digit('8').y);
        // the command keys in the right column: Cancelar beside 3, Corrigir beside 6, Confirmar
        // last
        EXPECT_TRUE(beside(digit('3'), keyOf(l, KeyRole::Cancel).rect));
        EXPECT_TRUE(beside(digit('6'), keyOf(l, KeyRole::Correct).rect));
        EXPECT_GE(keyOf(l, KeyRole::Confirm).rect.bottom(), digit('0').bottom());
        EXPECT_LT(l.entry.bottom(), digit('1').y) << "what was typed, above the keys";
    }
}

TEST(Layout, TheKeyboardHasQwertyRows) {
    for (const auto& c : kScreens) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.panel = Panel::Keyboard;
        const Layout l = layOut(r);
        for (const std::string row : kKeyboardRows) {
            for (size_t i = 1; i < row.size(); ++i) {
                EXPECT_TRUE(beside(keyOf(l, KeyRole::Character, row[i - 1]).rect,
                                   keyOf(l, KeyRole::Character, row[i]).rect))
                    << row[i - 1] << row[i];
            }
        }
        const auto y = [&](char k) { return keyOf(l, KeyRole::Character, k).rect.y; };
        EXPECT_LT(y('1'), y('Q'));
        EXPECT_LT(y('Q'), y('A'));
        EXPECT_LT(y('A'), y('Z'));
        EXPECT_GT(keyOf(l, KeyRole::Character, 'A').rect.x,
                  keyOf(l, KeyRole::Character, 'Q').rect.x)
            << "each row set in";
        const Rect confirm = keyOf(l, KeyRole::Confirm).rect;
        EXPECT_GT(confirm.y, y('Z'));
        EXPECT_TRUE(beside(keyOf(l, KeyRole::Cancel).rect, keyOf(l, KeyRole::Correct).rect));
        EXPECT_TRUE(beside(keyOf(l, KeyRole::Correct).rect, confirm));
    }
}

TEST(Layout, SideKeysChooseTheOptionBesideThem) {
    for (const auto& c : {kScreens[1], kScreens[2], kScreens[3]}) {
        LayoutRequest r;
        r.screen = {c.width, c.height, pixelsPerMm(c)};
        r.options = 8;
        const Layout l = layOut(r);
        ASSERT_EQ(l.orientation, Orientation::Landscape);
        EXPECT_GT(l.panel.x, l.face.right()) << "the panel at the right, beside F5-F8";
        for (int i = 0; i < 8; ++i) {
            EXPECT_EQ(l.sideKeyOption[static_cast<size_t>(i)], i) << "F" << i + 1;
            const Rect& b = l.options[static_cast<size_t>(i)];
            if (i >= 4) {  // F5 beside F1's row, F6 beside F2's...
                EXPECT_EQ(b.y, l.options[static_cast<size_t>(i - 4)].y);
                EXPECT_GT(b.x, l.options[static_cast<size_t>(i - 4)].right());
            }
            if (i % 4 > 0) {
                EXPECT_GT(b.y, l.options[static_cast<size_t>(i - 1)].y) << "top to bottom";
            }
        }
        // one column: both sides' keys choose the option of their row, which stays where it is
        // however many options there are
        r.options = 3;
        const Layout three = layOut(r);
        EXPECT_EQ(three.sideKeyOption[0], 0);
        EXPECT_EQ(three.sideKeyOption[4], 0);
        EXPECT_EQ(three.sideKeyOption[6], 2);
        EXPECT_EQ(three.sideKeyOption[3], -1);
        EXPECT_EQ(three.options[1].y, l.options[1].y);
    }
}

TEST(Layout, ThePortraitScreenStacksFaceCaptionsPanelAndButtons) {
    LayoutRequest r;
    r.screen = {1080, 1920, pixelsPerMm(kScreens[0])};
    r.panel = Panel::Keyboard;
    const Layout l = layOut(r);
    EXPECT_EQ(l.orientation, Orientation::Portrait);
    EXPECT_LT(l.face.bottom(), l.captions.y);
    EXPECT_LT(l.captions.bottom(), l.panel.y);
    EXPECT_LT(l.entry.bottom(), l.keys.front().rect.y);
    EXPECT_LT(l.panel.bottom(), l.repeat.y);
    EXPECT_GT(l.face.height, 1920 / 3) << "the face is large";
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
    for (const auto& pair : palette::kEdgePairs) {
        EXPECT_GE(contrastRatio(pair.text, pair.background), 3.0) << pair.what;
    }
}

}  // namespace
}  // namespace rosto::ui
