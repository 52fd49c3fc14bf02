#pragma once

// Where everything goes on the kiosk's screen, computed, not drawn: the face, the caption band,
// the option buttons, the entry field and the attendant's own buttons (Repetir, volume,
// leitura labial), for the screens terminals have — portrait 1080x1920, landscape 1920x1080,
// 4:3 ATM screens. Sizes follow the display's real size: touch targets at least 9 mm (and 44 px
// at 96 dpi), text at least 4.8 mm tall, captions larger (ADA 2010 §707, WCAG 2.2). On
// landscape and 4:3 screens the options stand in two columns at the screen's edges, beside an
// ATM's side keys: F1-F4 left, F5-F8 right, top to bottom.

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
    double pixelsPerMm = 96 / 25.4;  // the display's real density (SDL's DPI, else 96 dpi)
};

enum class Orientation { Portrait, Landscape };

struct LayoutRequest {
    Screen screen;
    int faceWidth = 600;  // the presenter's face as drawn (its aspect is kept)
    int faceHeight = 800;
    double maxFaceScale = 1.5;  // a photograph is never enlarged more than this
    int options = 0;            // 0 to 8 buttons
    bool entryField = false;    // digits or text being typed
    bool lipReading = false;    // larger face and captions
};

struct Button {
    Rect rect;
    std::string sideKey;  // "F1".."F8" on landscape and 4:3 screens, "" on portrait
};

struct Layout {
    Orientation orientation = Orientation::Landscape;
    Rect face;             // where the face is shown
    Rect faceSource;       // the part of the face image shown there (face pixels): all of it, or in
                           // lip-reading mode the lower three quarters, so the mouth is larger
    double faceScale = 1;  // screen pixels per face pixel
    Rect captions;
    int captionFontPx = 0;
    int textFontPx = 0;   // button labels and the entry field
    int minTargetPx = 0;  // the smallest touch target this screen allows
    std::vector<Button> options;
    Rect entry;  // empty when no field is shown
    Rect repeat, volumeDown, volumeUp, lipReadingToggle;
};

// The layout for `request`; every rectangle lies inside the screen and none overlaps another.
Layout layOut(const LayoutRequest& request);

// Font pixels for text whose capital letters stand `mm` millimetres tall (a sans-serif capital
// is about 0.7 of the font size).
int fontPxForCapHeight(double mm, double pixelsPerMm);

}  // namespace rosto::ui
