#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::ui {

namespace {

constexpr double kReferencePixelsPerMm = 96 / 25.4;  // 96 dpi, where 44 px is the target size
constexpr double kCapHeightOfFont = 0.7;             // capital height / font size, sans serif
constexpr double kMinKeyMm = 12;                     // ABNT NBR 15250's keys, and a finger's
constexpr double kKeyGapMm = 2.5;                    // at least 2 mm between keys
constexpr double kTargetGapMm = 5;       // between targets of different actions (options, buttons)
constexpr double kLargestKeyMm = 18;     // a keyboard's; larger only wastes room
constexpr double kLargestPadKeyMm = 24;  // the keypad's ten keys, for any finger

int px(double mm, double pixelsPerMm) {
    return static_cast<int>(std::lround(mm * pixelsPerMm));
}

// The sizes one screen's layout is made of.
struct Metrics {
    double ppm = kReferencePixelsPerMm;
    int margin = 0, gap = 0, buttonH = 0, captionsH = 0;
    int keyMin = 0, keyMax = 0, keyGap = 0, entryH = 0, noticeH = 0;

    // The room a keyboard takes: the entry, its notice and five rows of keys.
    int keyboardHeight() const { return entryH + noticeH + 2 * gap + 5 * keyMax + 4 * keyGap; }
    int keyboardMinWidth() const { return 10 * keyMin + 9 * keyGap; }
};

Metrics metricsFor(const LayoutRequest& r, Layout& out) {
    Metrics m;
    m.ppm = r.screen.pixelsPerMm > 0 ? r.screen.pixelsPerMm : kReferencePixelsPerMm;
    out.pixelsPerMm = m.ppm;
    out.minTargetPx =
        std::max(px(9, m.ppm), static_cast<int>(std::lround(44 * m.ppm / kReferencePixelsPerMm)));
    out.textFontPx = fontPxForCapHeight(r.lipReading ? 6.0 : 4.8, m.ppm);
    out.captionFontPx = fontPxForCapHeight(r.lipReading ? 9.6 : 6.4, m.ppm);
    // the minimums rounded up: a key of 11.9 mm is not a 12 mm key
    out.minKeyPx = std::max(static_cast<int>(std::ceil(kMinKeyMm * m.ppm)), out.minTargetPx);
    out.minKeyGapPx = static_cast<int>(std::ceil(2 * m.ppm));
    out.minTargetGapPx = static_cast<int>(std::ceil(kTargetGapMm * m.ppm));
    m.margin = px(4, m.ppm);
    m.gap = px(3, m.ppm);
    // every button a finger presses as large as a key (ABNT NBR 15250), not only the keypad's
    m.buttonH = std::max(out.minKeyPx, static_cast<int>(out.textFontPx * 2.2));
    const int captionLines = r.lipReading ? 2 : 3;
    m.captionsH = static_cast<int>(captionLines * out.captionFontPx * 1.3) + 2 * m.gap;
    m.keyMin = out.minKeyPx;
    m.keyMax = std::max(m.keyMin, px(kLargestKeyMm, m.ppm));
    m.keyGap = std::max(out.minKeyGapPx, px(kKeyGapMm, m.ppm));
    m.entryH = std::max(out.minTargetPx, static_cast<int>(out.textFontPx * 1.6));
    m.noticeH = static_cast<int>(out.textFontPx * 1.3);
    return m;
}

// The face, aspect kept, as large as `region` allows up to `maxScale`, centred in the region.
void placeFace(const LayoutRequest& r, const Rect& region, Layout& out) {
    // Lip reading shows the face from the forehead down: hair and crown give way to the mouth.
    const int top = r.lipReading ? r.faceHeight / 4 : 0;
    out.faceSource = {0, top, r.faceWidth, r.faceHeight - top};
    const double scale = std::max(
        0.0,
        std::min({static_cast<double>(region.width) / out.faceSource.width,
                  static_cast<double>(region.height) / out.faceSource.height, r.maxFaceScale}));
    const int w = static_cast<int>(out.faceSource.width * scale);
    const int h = static_cast<int>(out.faceSource.height * scale);
    out.faceScale = scale;
    out.face = {region.x + (region.width - w) / 2, region.y + (region.height - h) / 2, w, h};
}

// The attendant's own buttons in one row across `row`.
void placeUtilities(const Rect& row, int gap, Layout& out) {
    const int w = (row.width - 3 * gap) / 4;
    Rect* buttons[] = {&out.repeat, &out.volumeDown, &out.volumeUp, &out.lipReadingToggle};
    for (int i = 0; i < 4; ++i) {
        *buttons[i] = {row.x + i * (w + gap), row.y, w, row.height};
    }
}

// Options in four rows, the left column first: a row stays where its side keys are, however
// many options there are.
void placeOptions(const LayoutRequest& r, const Metrics& m, Layout& out) {
    const Rect& p = out.panel;
    // two lines: the hand-off's status wraps on a 4:3 screen's half, and must not run into the
    // button under it
    out.notice = {p.x, p.y, p.width, 2 * m.noticeH};
    const int options = std::clamp(r.options, 0, 8);
    const int columns = options <= 4 ? 1 : 2;
    const int top = out.notice.bottom() + m.gap;
    const int slotH = (p.bottom() - top - 3 * out.minTargetGapPx) / 4;
    const int optionH =
        std::clamp(static_cast<int>(m.buttonH * 1.4), out.minKeyPx, std::max(out.minKeyPx, slotH));
    const int columnW = (p.width - (columns - 1) * out.minTargetGapPx) / columns;
    for (int i = 0; i < options; ++i) {
        const int column = i / 4;
        const int row = i % 4;
        out.options.push_back({p.x + column * (columnW + out.minTargetGapPx),
                               top + row * (optionH + out.minTargetGapPx), columnW, optionH});
        out.sideKeyOption[static_cast<size_t>(column * 4 + row)] = i;
        if (columns == 1) {
            out.sideKeyOption[static_cast<size_t>(4 + row)] = i;
        }
    }
}

// The entry field and its notice above `keysH` of keys, all `width` wide and centred in the
// panel; returns where the keys start.
int placeEntry(const Metrics& m, int width, int keysH, Layout& out) {
    const Rect& p = out.panel;
    const int x = p.x + (p.width - width) / 2;
    const int blockH = m.entryH + m.noticeH + 2 * m.gap + keysH;
    out.entry = {x, p.y + std::max(0, (p.height - blockH) / 2), width, m.entryH};
    out.notice = {x, out.entry.bottom() + m.gap, width, m.noticeH};
    return out.notice.bottom() + m.gap;
}

void addKey(Layout& out, Rect rect, KeyRole role, char c = 0) {
    out.keys.push_back({rect, role, c});
}

// 1-2-3 on the top row, 0 under 8 (a telephone's or a PIN pad's order, not a calculator's);
// the command keys in a column at the right as the ECBS pad has them: Cancelar beside 3,
// Corrigir beside 6, Confirmar last (here beside 9 and 0, twice as tall).
void placeKeypad(const LayoutRequest& r, const Metrics& m, Layout& out) {
    (void)r;
    const Rect& p = out.panel;
    const int available = p.height - (m.entryH + m.noticeH + 2 * m.gap);
    const int largest = std::max(m.keyMin, px(kLargestPadKeyMm, m.ppm));
    const int keyH = std::clamp((available - 3 * m.keyGap) / 4, m.keyMin, largest);
    const int commandW = std::max(static_cast<int>(keyH * 2), out.textFontPx * 6);
    const int keyW =
        std::clamp((p.width - commandW - 3 * m.keyGap) / 3, m.keyMin, static_cast<int>(keyH * 1.3));
    const int blockW = 3 * keyW + commandW + 3 * m.keyGap;
    const int top = placeEntry(m, blockW, 4 * keyH + 3 * m.keyGap, out);
    const int left = out.entry.x;
    const auto at = [&](int column, int row, int w, int rows) {
        return Rect{left + column * (keyW + m.keyGap), top + row * (keyH + m.keyGap), w,
                    rows * keyH + (rows - 1) * m.keyGap};
    };
    for (int d = 1; d <= 9; ++d) {
        addKey(out, at((d - 1) % 3, (d - 1) / 3, keyW, 1), KeyRole::Character,
               static_cast<char>('0' + d));
    }
    addKey(out, at(1, 3, keyW, 1), KeyRole::Character, '0');
    addKey(out, at(3, 0, commandW, 1), KeyRole::Cancel);
    addKey(out, at(3, 1, commandW, 1), KeyRole::Correct);
    addKey(out, at(3, 2, commandW, 2), KeyRole::Confirm);
}

// Four rows of characters, each row set in half a key from the one above as on a typewriter,
// and a row of the three command keys.
void placeKeyboard(const Metrics& m, Layout& out) {
    const Rect& p = out.panel;
    const int available = p.height - (m.entryH + m.noticeH + 2 * m.gap);
    const int keyH = std::clamp((available - 4 * m.keyGap) / 5, m.keyMin, m.keyMax);
    const int keyW =
        std::clamp((p.width - 9 * m.keyGap) / 10, m.keyMin, static_cast<int>(keyH * 1.3));
    const int blockW = 10 * keyW + 9 * m.keyGap;
    const int top = placeEntry(m, blockW, 5 * keyH + 4 * m.keyGap, out);
    const int left = out.entry.x;
    for (size_t row = 0; row < kKeyboardRows.size(); ++row) {
        const std::string characters = kKeyboardRows[row];
        const int indent = row < 2 ? 0 : static_cast<int>(row - 1) * (keyW + m.keyGap) / 2;
        for (size_t i = 0; i < characters.size(); ++i) {
            addKey(out,
                   {left + indent + static_cast<int>(i) * (keyW + m.keyGap),
                    top + static_cast<int>(row) * (keyH + m.keyGap), keyW, keyH},
                   KeyRole::Character, characters[i]);
        }
    }
    const int commandW = (blockW - 2 * m.keyGap) / 3;
    const int y = top + 4 * (keyH + m.keyGap);
    const KeyRole commands[] = {KeyRole::Cancel, KeyRole::Correct, KeyRole::Confirm};
    for (int i = 0; i < 3; ++i) {
        addKey(out, {left + i * (commandW + m.keyGap), y, commandW, keyH}, commands[i]);
    }
}

void fillPanel(const LayoutRequest& r, const Metrics& m, Layout& out) {
    switch (r.panel) {
        case Panel::Options:
            placeOptions(r, m, out);
            break;
        case Panel::Keypad:
            placeKeypad(r, m, out);
            break;
        case Panel::Keyboard:
            placeKeyboard(m, out);
            break;
    }
}

}  // namespace

int fontPxForCapHeight(double mm, double pixelsPerMm) {
    return static_cast<int>(std::ceil(mm / kCapHeightOfFont * pixelsPerMm));
}

// The service's name (and logo) in a header along the top of every screen. Landscape, 4:3 and
// 5:4: the face at the left, the panel at the right (beside the right-hand
// side keys), the caption band across both. Portrait: the face on top, then the caption band,
// then the panel. The attendant's buttons along the bottom edge on every screen. The panel is
// sized for the largest thing it shows (the keyboard), so nothing else moves when it changes.
Layout layOut(const LayoutRequest& r) {
    Layout out;
    const Screen& s = r.screen;
    const Metrics m = metricsFor(r, out);
    out.orientation = s.height > s.width ? Orientation::Portrait : Orientation::Landscape;
    const Rect utilities{m.margin, s.height - m.margin - m.buttonH, s.width - 2 * m.margin,
                         m.buttonH};
    out.header = {0, 0, s.width, out.textFontPx * 2};
    const int top = out.header.bottom() + m.margin;
    if (out.orientation == Orientation::Landscape) {
        out.captions = {m.margin, utilities.y - m.gap - m.captionsH, s.width - 2 * m.margin,
                        m.captionsH};
        const int upperH = out.captions.y - m.gap - top;
        const int panelW =
            std::min(s.width - 2 * m.margin - m.gap - out.minTargetPx,
                     std::max(static_cast<int>(s.width * 0.48), m.keyboardMinWidth()));
        out.panel = {s.width - m.margin - panelW, top, panelW, upperH};
        placeFace(r, {m.margin, top, out.panel.x - m.gap - m.margin, upperH}, out);
    } else {
        const int panelH = std::min(m.keyboardHeight(), s.height / 3);
        out.panel = {m.margin, utilities.y - out.minTargetGapPx - panelH, s.width - 2 * m.margin,
                     panelH};
        out.captions = {m.margin, out.panel.y - m.gap - m.captionsH, s.width - 2 * m.margin,
                        m.captionsH};
        placeFace(r, {m.margin, top, s.width - 2 * m.margin, out.captions.y - m.gap - top}, out);
    }
    fillPanel(r, m, out);
    placeUtilities(utilities, out.minTargetGapPx, out);
    return out;
}

}  // namespace rosto::ui
