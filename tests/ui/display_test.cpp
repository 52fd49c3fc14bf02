// The real SDL2 on its offscreen driver (no display here): a frame drawn from a layout, saved
// as a PNG, read back and looked at pixel by pixel.

#include "rosto/ui/display.hpp"
#include "rosto/ui/palette.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "rosto/synth/png_io.hpp"
#include "support/temp_dir.hpp"

namespace rosto::ui {
namespace {

std::unique_ptr<Display> openOffscreen(int width, int height, bool lockedDown = false) {
    for (const char* driver : {"offscreen", "dummy"}) {
        ::setenv("SDL_VIDEODRIVER", driver, 1);
        try {
            Display::Options o;
            o.width = width;
            o.height = height;
            o.lockedDown = lockedDown;
            return std::make_unique<Display>(o);
        } catch (const std::runtime_error&) {
        }
    }
    return nullptr;
}

synth::RgbaImage gradientFace(int w, int h) {
    synth::RgbaImage face(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            uint8_t* p = face.at(x, y);
            p[0] = static_cast<uint8_t>(200 + x * 50 / w);
            p[1] = static_cast<uint8_t>(100 + y * 100 / h);
            p[2] = 60;
            p[3] = 255;
        }
    }
    return face;
}

bool near(const uint8_t* p, int r, int g, int b, int tolerance) {
    return std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
           std::abs(p[2] - b) <= tolerance;
}

// How many pixels of `rect` differ from its fill colour (the one at its corner): text drawn.
int inkIn(const synth::RgbaImage& shot, const Rect& rect) {
    const uint8_t* fill = shot.at(rect.x + 1, rect.y + 1);
    int ink = 0;
    for (int y = rect.y + 2; y < rect.bottom() - 2; ++y) {
        for (int x = rect.x + 2; x < rect.right() - 2; ++x) {
            ink += near(shot.at(x, y), fill[0], fill[1], fill[2], 40) ? 0 : 1;
        }
    }
    return ink;
}

// Alt+F4 (or the window manager's close) ends a developer's window, never a customer's
// terminal; keys still reach the attendant.
TEST(Display, ALockedDownDisplayIgnoresRequestsToClose) {
    for (const bool locked : {false, true}) {
        auto display = openOffscreen(320, 240, locked);
        if (!display) {
            GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
        }
        display->simulateCloseRequest();
        display->simulateKey(Key::Digit5);
        const std::vector<InputEvent> events = display->poll();
        const bool quit = std::any_of(events.begin(), events.end(), [](const InputEvent& e) {
            return e.kind == InputEvent::Kind::Quit;
        });
        EXPECT_EQ(quit, !locked) << (locked ? "locked down" : "a developer's window");
        EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const InputEvent& e) {
            return e.kind == InputEvent::Kind::Key && e.key == Key::Digit5;
        }));
    }
}

TEST(Display, DrawsTheFaceCaptionsAndLabelledButtonsAndSavesWhatItShowed) {
    auto display = openOffscreen(1024, 768);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    const Screen screen = display->screen();
    ASSERT_EQ(screen.width, 1024);
    ASSERT_EQ(screen.height, 768);
    LayoutRequest request;
    request.screen = screen;
    request.options = 8;
    const Layout layout = layOut(request);

    const synth::RgbaImage face = gradientFace(600, 800);
    Frame frame;
    frame.face = &face;
    frame.faceSource = layout.faceSource;
    frame.faceRect = layout.face;
    frame.caption = "Olá! Eu sou a Ana, do Banco Exemplo. Como posso ajudar?";
    frame.highlightOffset = frame.caption.find("Ana");
    frame.highlightLength = 3;
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    frame.textFontPx = layout.textFontPx;
    // as long as labels get (the script check warns beyond 28 characters)
    const char* labels[] = {"Saldo",         "Cartão bloqueado",    "Falar com um atendente",
                            "Extrato",       "Preparo para exames", "Confirmar presença",
                            "Sim, cancelar", "Regras de bagagem"};
    for (size_t i = 0; i < layout.options.size(); ++i) {
        frame.buttons.push_back({layout.options[i], labels[i], std::to_string(i + 1)});
        const auto& b = frame.buttons.back();
        const auto lines = display->labelLines(b, layout.textFontPx);
        EXPECT_LE(lines.size(), 2u) << b.label;
        for (const auto& line : lines) {
            EXPECT_LE(display->textWidth(line, layout.textFontPx) +
                          display->textWidth(b.badge, layout.textFontPx) + layout.textFontPx,
                      b.rect.width - layout.textFontPx)
                << "'" << line << "' of '" << b.label << "' fits its button";
        }
    }
    display->show(frame);

    test::TempDir dir;
    const auto file = dir.path() / "screen.png";
    display->saveScreenshot(file);
    const synth::RgbaImage shot = synth::readPngRgba(file);
    ASSERT_EQ(shot.width, 1024);
    ASSERT_EQ(shot.height, 768);
    // the face, scaled into its rectangle: the gradient's corners are where they belong
    const uint8_t* topLeft = shot.at(layout.face.x + 2, layout.face.y + 2);
    const uint8_t* bottomRight = shot.at(layout.face.right() - 3, layout.face.bottom() - 3);
    EXPECT_TRUE(near(topLeft, 200, 100, 60, 6)) << int(topLeft[0]) << "," << int(topLeft[1]);
    EXPECT_TRUE(near(bottomRight, 250, 200, 60, 6))
        << int(bottomRight[0]) << "," << int(bottomRight[1]);
    // captions drawn, with the spoken word highlighted in yellow
    EXPECT_GT(inkIn(shot, layout.captions), 500);
    int highlighted = 0;
    for (int y = layout.captions.y; y < layout.captions.bottom(); ++y) {
        for (int x = layout.captions.x; x < layout.captions.right(); ++x) {
            highlighted += near(shot.at(x, y), 0xFF, 0xD2, 0x4A, 10) ? 1 : 0;
        }
    }
    EXPECT_GT(highlighted, 200) << "the word being spoken is highlighted";
    // every button carries its label, and the label stays inside it (a ring of backdrop
    // around each button has no ink)
    for (const auto& b : frame.buttons) {
        EXPECT_GT(inkIn(shot, b.rect), 80) << b.label;
        const Rect ring{b.rect.x - 6, b.rect.y - 6, b.rect.width + 12, b.rect.height + 12};
        int outside = 0;
        for (int y = std::max(0, ring.y); y < std::min(shot.height, ring.bottom()); ++y) {
            for (int x = std::max(0, ring.x); x < std::min(shot.width, ring.right()); ++x) {
                const bool inButton =
                    x >= b.rect.x && x < b.rect.right() && y >= b.rect.y && y < b.rect.bottom();
                outside += !inButton && !near(shot.at(x, y), 0xE6, 0xE8, 0xE4, 8) ? 1 : 0;
            }
        }
        EXPECT_EQ(outside, 0) << b.label << " spills out of its button";
    }
    // each option's key in a yellow badge at its left
    for (const auto& b : frame.buttons) {
        int yellow = 0;
        for (int y = b.rect.y; y < b.rect.bottom(); ++y) {
            for (int x = b.rect.x; x < b.rect.x + b.rect.height; ++x) {
                yellow += near(shot.at(x, y), 0xFF, 0xD2, 0x4A, 10) ? 1 : 0;
            }
        }
        EXPECT_GT(yellow, 200) << b.label << ": its key " << b.badge;
    }
}

int pixelsOf(const synth::RgbaImage& shot, const Rect& r, Colour c) {
    int n = 0;
    for (int y = r.y; y < r.bottom(); ++y) {
        for (int x = r.x; x < r.right(); ++x) {
            n += near(shot.at(x, y), c.r, c.g, c.b, 10) ? 1 : 0;
        }
    }
    return n;
}

// A service's own look: its name and logo in a header along the top, its colours for the
// buttons, the keys' badges and the backdrop.
TEST(Display, DrawsTheServicesHeaderLogoAndColours) {
    auto display = openOffscreen(1024, 768);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    LayoutRequest request;
    request.screen = display->screen();
    request.options = 2;
    const Layout layout = layOut(request);
    synth::RgbaImage logo(40, 40);
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) {
            uint8_t* p = logo.at(x, y);
            p[0] = 0xE0, p[1] = 0x10, p[2] = 0x10, p[3] = 255;
        }
    }
    Frame frame;
    frame.theme = {{0x0B, 0x5D, 0x3B}, {0xFF, 0xB0, 0x00}, {0xE8, 0xEE, 0xEA}};
    frame.header = "Banco Exemplo";
    frame.headerRect = layout.header;
    frame.logo = &logo;
    frame.logoVersion = 1;
    frame.textFontPx = layout.textFontPx;
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    frame.buttons.push_back({layout.options[0], "Saldo", "1"});
    display->show(frame);
    test::TempDir dir;
    display->saveScreenshot(dir.path() / "look.png");
    const synth::RgbaImage shot = synth::readPngRgba(dir.path() / "look.png");
    const Rect& h = layout.header;
    EXPECT_GT(pixelsOf(shot, h, frame.theme.button), h.width * h.height / 2) << "the header";
    EXPECT_GT(pixelsOf(shot, h, {0xE0, 0x10, 0x10}), 100) << "the logo in it";
    EXPECT_GT(pixelsOf(shot, h, {0xFF, 0xFF, 0xFF}), 50) << "the service's name in white";
    EXPECT_GT(pixelsOf(shot, layout.options[0], frame.theme.button),
              layout.options[0].width * layout.options[0].height / 2);
    EXPECT_GT(pixelsOf(shot, layout.options[0], frame.theme.highlight), 200) << "the key's badge";
    EXPECT_GT(pixelsOf(shot, layout.options[1], frame.theme.backdrop),
              layout.options[1].width * layout.options[1].height * 9 / 10)
        << "the backdrop where nothing is";
}

// The keypad as a PIN pad draws it: light keys with their digits, the command keys in their
// colours, a key under the finger dark, a key not available now greyed; the entry shows what
// was typed and, fainter, the places to come; the notice says what is expected.
TEST(Display, DrawsTheKeypadInAPinPadsColours) {
    auto display = openOffscreen(1024, 768);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    LayoutRequest request;
    request.screen = display->screen();
    request.panel = Panel::Keypad;
    const Layout layout = layOut(request);
    Frame frame;
    frame.textFontPx = layout.textFontPx;
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    for (const KeyButton& k : layout.keys) {
        ButtonView b{k.rect, std::string(1, k.character), "", ButtonStyle::Key};
        if (k.role == KeyRole::Correct) {
            b = {k.rect, "Corrigir", "", ButtonStyle::Correct};
        } else if (k.role == KeyRole::Cancel) {
            b = {k.rect, "Cancelar", "", ButtonStyle::Cancel};
        } else if (k.role == KeyRole::Confirm) {
            b = {k.rect, "Confirmar", "", ButtonStyle::Confirm, false};
        }
        b.pressed = k.character == '5';
        frame.buttons.push_back(b);
    }
    frame.entry = "529.9";
    frame.entryToCome = "__.___-__";
    frame.entryRect = layout.entry;
    frame.notice = "Os 11 números do CPF";
    frame.noticeRect = layout.notice;
    display->show(frame);
    test::TempDir dir;
    display->saveScreenshot(dir.path() / "keypad.png");
    const synth::RgbaImage shot = synth::readPngRgba(dir.path() / "keypad.png");
    for (const auto& b : frame.buttons) {
        const Rect inside{b.rect.x + 2, b.rect.y + 2, b.rect.width - 4, b.rect.height - 4};
        const int area = inside.width * inside.height;
        const Colour paper = !b.enabled                        ? palette::kDisabled
                             : b.pressed                       ? palette::kPressed
                             : b.style == ButtonStyle::Correct ? palette::kCorrect
                             : b.style == ButtonStyle::Cancel  ? palette::kCancel
                             : b.style == ButtonStyle::Confirm ? palette::kConfirm
                                                               : palette::kKey;
        EXPECT_GT(pixelsOf(shot, inside, paper), area / 2) << b.label;
        EXPECT_GT(inkIn(shot, inside), 20) << b.label << " carries its label";
    }
    EXPECT_GT(pixelsOf(shot, layout.entry, palette::kEntryText), 20) << "what was typed";
    EXPECT_GT(pixelsOf(shot, layout.entry, palette::kEntryToCome), 20) << "the places to come";
    EXPECT_GT(pixelsOf(shot, layout.notice, palette::kNoticeText), 20) << "what is expected";
}

// The face goes to the GPU only when its version changes: a frame at rest costs no upload.
TEST(Display, UploadsTheFaceOnlyWhenItsVersionChanges) {
    auto display = openOffscreen(640, 480);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    synth::RgbaImage face = gradientFace(300, 400);
    Frame frame;
    frame.face = &face;
    frame.faceSource = {0, 0, 300, 400};
    frame.faceRect = {170, 40, 300, 400};
    frame.captionRect = {0, 450, 640, 30};
    frame.faceVersion = 1;
    test::TempDir dir;
    const auto shownAt = [&](const std::string& name) {
        display->show(frame);
        display->saveScreenshot(dir.path() / name);
        const synth::RgbaImage shot = synth::readPngRgba(dir.path() / name);
        const uint8_t* p = shot.at(320, 240);
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    const auto first = shownAt("a.png");
    for (size_t i = 0; i < face.pixels.size(); i += 4) {
        face.pixels[i] = 0;  // the same image, drawn anew: red gone
    }
    EXPECT_EQ(shownAt("b.png"), first) << "same version: the texture was kept";
    frame.faceVersion = 2;
    EXPECT_LT(shownAt("c.png")[0], 10) << "new version: the new pixels are shown";
}

// The mouth and the closed eyes are layers over the face, in face pixels, scaled with it; the
// mouth's straight alpha blends it in; breathing zooms the face about its bottom centre.
TEST(Display, DrawsTheMouthAndEyeLayersOverTheFace) {
    auto display = openOffscreen(640, 480);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    const synth::RgbaImage face = gradientFace(300, 400);
    synth::RgbaImage mouth(40, 20);
    for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 40; ++x) {
            uint8_t* p = mouth.at(x, y);
            p[0] = 0, p[1] = 0, p[2] = 255;
            p[3] = x < 20 ? 255 : 0;  // the right half transparent: the face shows through
        }
    }
    synth::RgbaImage eyes(60, 10);
    std::fill(eyes.pixels.begin(), eyes.pixels.end(), uint8_t{255});  // white
    Frame frame;
    frame.face = &face;
    frame.faceVersion = 1;
    frame.faceSource = {0, 100, 300, 300};  // the lower three quarters, shown 1:1
    frame.faceRect = {170, 40, 300, 300};
    frame.captionRect = {0, 450, 640, 30};
    frame.mouth = {&mouth, 1, 100, 300};
    frame.eyes = {&eyes, 1, 50, 150};
    test::TempDir dir;
    display->show(frame);
    display->saveScreenshot(dir.path() / "a.png");
    const synth::RgbaImage shot = synth::readPngRgba(dir.path() / "a.png");
    // face (100, 300) is on screen at (170 + 100, 40 + 200)
    EXPECT_TRUE(near(shot.at(270 + 10, 240 + 10), 0, 0, 255, 8));
    const uint8_t* under = face.at(100 + 30, 300 + 10);
    EXPECT_TRUE(near(shot.at(270 + 30, 240 + 10), under[0], under[1], under[2], 8));
    EXPECT_TRUE(near(shot.at(170 + 50 + 30, 40 + 50 + 5), 255, 255, 255, 8));
    // breathing: zoomed about the bottom centre, the top of the face rises, the bottom stays
    frame.faceZoom = 1.02;
    frame.mouth.image = nullptr;
    frame.eyes.image = nullptr;
    display->show(frame);
    display->saveScreenshot(dir.path() / "b.png");
    const synth::RgbaImage zoomed = synth::readPngRgba(dir.path() / "b.png");
    const uint8_t* bottom = face.at(150, 398);
    EXPECT_TRUE(near(zoomed.at(320, 338), bottom[0], bottom[1], bottom[2], 8));
    const uint8_t* wasHigher = shot.at(320, 60);
    const uint8_t* nowHigher = zoomed.at(320, 60);
    EXPECT_GT(nowHigher[1], wasHigher[1]) << "the green rises with y: the face moved up";
    EXPECT_TRUE(near(zoomed.at(320, 30), 0xE6, 0xE8, 0xE4, 4)) << "nothing drawn above the face";
}

// A caption longer than its band scrolls to keep its focus in view (the word being spoken, the
// end once said); one that fits never moves.
TEST(Display, ALongCaptionScrollsToItsFocus) {
    auto display = openOffscreen(640, 480);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    test::TempDir dir;
    Frame frame;
    frame.captionRect = {20, 300, 600, 90};  // two lines at 32 px
    const auto band = [&](size_t focus, const std::string& name) {
        frame.captionFocus = focus;
        display->show(frame);
        display->saveScreenshot(dir.path() / name);
        const synth::RgbaImage shot = synth::readPngRgba(dir.path() / name);
        std::vector<uint8_t> pixels;
        for (int y = 300; y < 390; ++y) {
            pixels.insert(pixels.end(), shot.at(20, y), shot.at(20, y) + 600 * 4);
        }
        return pixels;
    };
    frame.caption =
        "Estes são os últimos lançamentos da conta com final •••56. Em 10/12/2026, "
        "supermercado, R$ 87,40. Em 11/12/2026, farmácia, R$ 32,15. Em 12/12/2026, "
        "transferência recebida, R$ 1.200,00.";
    const auto start = band(0, "a.png");
    const auto end = band(frame.caption.size(), "b.png");
    EXPECT_NE(start, end) << "the last lines shown at the end";
    frame.caption = "Posso ajudar em mais alguma coisa?";
    const auto fits = band(0, "c.png");
    const auto fitsAtEnd = band(frame.caption.size(), "d.png");
    size_t differ = 0;
    for (size_t i = 0; i < fits.size(); ++i) {
        differ += fits[i] != fitsAtEnd[i] ? 1 : 0;
    }
    EXPECT_EQ(differ, 0u) << "of " << fits.size();
}

// Every letter of Brazilian Portuguese and the symbols the kiosk writes are in the font.
TEST(Display, TheFontHasEveryPortugueseCharacter) {
    auto display = openOffscreen(320, 240);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    EXPECT_TRUE(display->fontHas("ÁÀÂÃÉÊÍÓÔÕÚÜÇáàâãéêíóôõúüç ªº°§€R$•−–—“”‘’…"));
    EXPECT_FALSE(display->fontHas("\xE2\x80")) << "invalid UTF-8 is not drawable";
    EXPECT_FALSE(display->fontHas("中")) << "a Chinese character is not in DejaVu Sans";
}

TEST(Display, TranslatesKeysAndTouchesIntoTheProductsEvents) {
    auto display = openOffscreen(800, 600);
    if (!display) {
        GTEST_SKIP() << "SDL has neither the offscreen nor the dummy video driver here";
    }
    display->poll();  // whatever the window system sent at start
    // every key the product knows, through SDL's translation and back
    std::vector<Key> keys;
    for (int k = 0; k <= static_cast<int>(Key::Help); ++k) {
        keys.push_back(static_cast<Key>(k));
    }
    for (const Key key : keys) {
        display->simulateKey(key);
    }
    display->simulateLetter('Q');
    display->simulateLetter('R');
    display->simulateTouch(0.25, 0.5);
    const auto events = display->poll();
    ASSERT_EQ(events.size(), keys.size() + 3);
    for (size_t i = 0; i < keys.size(); ++i) {
        EXPECT_EQ(events[i].kind, InputEvent::Kind::Key);
        EXPECT_EQ(events[i].key, keys[i]) << nameOf(keys[i]);
    }
    // letters as letters: a code is typed with them; the kiosk decides what R and L do elsewhere
    EXPECT_EQ(events[keys.size()].kind, InputEvent::Kind::Letter);
    EXPECT_EQ(events[keys.size()].character, 'Q');
    EXPECT_EQ(events[keys.size() + 1].character, 'R');
    EXPECT_EQ(events.back().kind, InputEvent::Kind::Touch);
    EXPECT_EQ(events.back().x, 200);
    EXPECT_EQ(events.back().y, 300);
}

TEST(Keys, NamesDigitsAndSideKeys) {
    EXPECT_EQ(nameOf(Key::Digit0), "0");
    EXPECT_EQ(nameOf(Key::Digit9), "9");
    EXPECT_EQ(nameOf(Key::F3), "F3");
    EXPECT_EQ(nameOf(Key::LipReading), "LipReading");
    EXPECT_EQ(keyNamed("VolumeDown"), Key::VolumeDown);
    EXPECT_EQ(keyNamed("Enter"), Key::Enter);
    EXPECT_FALSE(keyNamed("F9").has_value());
    EXPECT_FALSE(keyNamed("").has_value());
    EXPECT_EQ(digitKey(7), Key::Digit7);
    EXPECT_EQ(digitOf(Key::Digit7), 7);
    EXPECT_FALSE(digitOf(Key::F1).has_value());
    EXPECT_EQ(sideKey(0), Key::F1);
    EXPECT_EQ(sideKeyIndex(Key::F8), 7);
    EXPECT_FALSE(sideKeyIndex(Key::Enter).has_value());
    EXPECT_THROW(sideKey(8), std::invalid_argument);
    EXPECT_THROW(digitKey(10), std::invalid_argument);
}

TEST(Rect, ContainsAPointInsideItsEdges) {
    const Rect r{10, 20, 30, 40};
    EXPECT_TRUE(r.contains(10, 20));
    EXPECT_TRUE(r.contains(39, 59));
    EXPECT_FALSE(r.contains(40, 30)) << "the right edge is outside";
    EXPECT_FALSE(r.contains(20, 60)) << "the bottom edge is outside";
    EXPECT_FALSE(r.contains(9, 30));
}

// Money is never broken across lines: at every width where the text wraps, "R$" goes down
// with its amount ("R$" then "1.234,56" on the next line read as two things, aloud too).
TEST(Display, ACurrencySignStaysWithItsAmountWhereverTheTextWraps) {
    ::setenv("SDL_VIDEODRIVER", "dummy", 1);
    Display::Options o;
    o.width = 800;
    o.height = 600;
    Display display(o);
    ButtonView b;
    b.label = "O saldo disponível é de R$ 1.234,56 hoje";
    int wrapped = 0;
    for (int width = 120; width <= 700; width += 4) {
        b.rect = {0, 0, width, 80};
        const auto lines = display.labelLines(b, 24);
        wrapped += lines.size() > 1 ? 1 : 0;
        for (const auto& line : lines) {
            EXPECT_FALSE(line.size() >= 3 && line.compare(line.size() - 3, 3, " R$") == 0)
                << "'" << line << "' at " << width << " px";
        }
    }
    EXPECT_GT(wrapped, 50) << "the widths tried wrap the text";
}

}  // namespace
}  // namespace rosto::ui
