#pragma once

// Where everything goes on the kiosk's screen, computed, not drawn: the face, the caption band,
// the panel where the customer answers (option buttons, a numeric keypad, a keyboard), and the
// attendant's own buttons (Repetir, volume, leitura labial), for the screens terminals have —
// portrait 1080x1920, landscape 1920x1080, 4:3 and 5:4 ATM screens.
//
// The face has one place and size for a screen (and the lip-reading choice): whatever the
// panel shows, it stays put, as an attendant does. Sizes follow the display's real size:
// touch targets at least 9 mm (and 44 px at 96 dpi), keys at least 12 mm with 2 mm between
// them, text at least 4.8 mm tall, captions larger (ADA 2010 §707, WCAG 2.2, ABNT NBR 15250).

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rosto::ui {

struct Rect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    int right() const { return x + width; }
    int bottom() const { return y + height; }
    bool empty() const { return width <= 0 || height <= 0; }
    bool contains(int px, int py) const {
        return px >= x && px < right() && py >= y && py < bottom();
    }
    bool contains(const Rect& r) const {
        return r.x >= x && r.y >= y && r.right() <= right() && r.bottom() <= bottom();
    }
    bool overlaps(const Rect& r) const {
        return x < r.right() && r.x < right() && y < r.bottom() && r.y < bottom();
    }
};

struct Screen {
    int width = 1920;
    int height = 1080;
    double pixelsPerMm = 96 / 25.4;  // the display's real density (kiosk.conf, SDL's DPI, else
                                     // the 96-dpi reference)
};

enum class Orientation { Portrait, Landscape };

// What the panel shows.
enum class Panel {
    Options,   // up to 8 buttons: a menu, Sim / Não, a small range of numbers
    Keypad,    // digits: 1-2-3 on top as on a telephone or PIN pad, Corrigir, Cancelar, Confirmar
    Keyboard,  // letters and digits in QWERTY rows, upper case, and the same three keys
};

enum class KeyRole { Character, Correct, Cancel, Confirm };

struct KeyButton {
    Rect rect;
    KeyRole role = KeyRole::Character;
    char character = 0;  // KeyRole::Character: '0'-'9', 'A'-'Z'
};

struct LayoutRequest {
    Screen screen;
    int faceWidth = 600;  // the presenter's face as drawn (its aspect is kept)
    int faceHeight = 800;
    double maxFaceScale = 1.5;  // a photograph is never enlarged more than this
    Panel panel = Panel::Options;
    int options = 0;          // Panel::Options: 0 to 8 buttons
    bool lipReading = false;  // larger face and captions
};

struct Layout {
    Orientation orientation = Orientation::Landscape;
    Rect face;             // where the face is shown: the same whatever the panel shows
    Rect faceSource;       // the part of the face image shown there (face pixels): all of it, or in
                           // lip-reading mode the lower three quarters, so the mouth is larger
    double faceScale = 1;  // screen pixels per face pixel
    Rect captions;
    int captionFontPx = 0;
    int textFontPx = 0;   // button labels, keys and the entry field
    int minTargetPx = 0;  // the smallest touch target this screen allows
    int minKeyPx = 0;     // the smallest key (12 mm), and the least space between keys (2 mm)
    int minKeyGapPx = 0;
    int minTargetGapPx = 0;  // the least space between targets of different actions (5 mm)
    double pixelsPerMm = 0;
    Rect header;                // the service's logo and name, along the top
    Rect panel;                 // where the customer answers
    std::vector<Rect> options;  // Panel::Options, top to bottom, left column first
    // The option each side key chooses, by position: F1-F4 the left column's rows, F5-F8 the
    // right column's (a single column answers both sides); -1: none.
    std::array<int, 8> sideKeyOption{-1, -1, -1, -1, -1, -1, -1, -1};
    Rect notice;  // one line of text at the panel's top: what an entry expects, a status
    Rect entry;   // Panel::Keypad and Keyboard: what was typed
    std::vector<KeyButton> keys;
    Rect repeat, volumeDown, volumeUp, lipReadingToggle;
};

// The layout for `request`; every rectangle lies inside the screen and none overlaps another.
Layout layOut(const LayoutRequest& request);

// Font pixels for text whose capital letters stand `mm` millimetres tall (a sans-serif capital
// is about 0.7 of the font size).
int fontPxForCapHeight(double mm, double pixelsPerMm);

// The keyboard's rows, as airline kiosks show them.
inline constexpr std::array<const char*, 4> kKeyboardRows{"1234567890", "QWERTYUIOP", "ASDFGHJKL",
                                                          "ZXCVBNM"};

}  // namespace rosto::ui
