#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::ui {

namespace {

constexpr double kReferencePixelsPerMm = 96 / 25.4;  // 96 dpi, where 44 px is the target size
constexpr double kCapHeightOfFont = 0.7;             // capital height / font size, sans serif

int px(double mm, double pixelsPerMm) {
    return static_cast<int>(std::lround(mm * pixelsPerMm));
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

}  // namespace

int fontPxForCapHeight(double mm, double pixelsPerMm) {
    return static_cast<int>(std::ceil(mm / kCapHeightOfFont * pixelsPerMm));
}

Layout layOut(const LayoutRequest& r) {
    Layout out;
    const Screen& s = r.screen;
    const double ppm = s.pixelsPerMm > 0 ? s.pixelsPerMm : kReferencePixelsPerMm;
    out.orientation = s.height > s.width ? Orientation::Portrait : Orientation::Landscape;
    out.minTargetPx =
        std::max(px(9, ppm), static_cast<int>(std::lround(44 * ppm / kReferencePixelsPerMm)));
    out.textFontPx = fontPxForCapHeight(r.lipReading ? 6.0 : 4.8, ppm);
    out.captionFontPx = fontPxForCapHeight(r.lipReading ? 9.6 : 6.4, ppm);
    const int margin = px(4, ppm);
    const int gap = px(3, ppm);
    const int buttonH = std::max(out.minTargetPx, static_cast<int>(out.textFontPx * 2.2));
    const int captionLines = r.lipReading ? 2 : 3;
    const int captionsH = static_cast<int>(captionLines * out.captionFontPx * 1.3) + 2 * gap;
    const int options = std::clamp(r.options, 0, 8);

    // The attendant's buttons along the bottom edge, on every screen.
    const Rect utilities{margin, s.height - margin - buttonH, s.width - 2 * margin, buttonH};

    if (out.orientation == Orientation::Landscape) {
        // Two columns at the edges, slot k of each column at a fixed height, as the side keys are.
        const int columnW = static_cast<int>(s.width * (r.lipReading ? 0.2 : 0.24));
        const int centreX = margin + columnW + gap;
        const int centreW = s.width - 2 * centreX;
        out.captions = {centreX, utilities.y - gap - captionsH, centreW, captionsH};
        int bottom = out.captions.y - gap;
        if (r.entryField) {
            out.entry = {centreX + centreW / 6, bottom - buttonH, centreW * 2 / 3, buttonH};
            bottom = out.entry.y - gap;
        }
        const int slotsTop = margin;
        const int slotsH = utilities.y - gap - slotsTop;
        const int slotH = (slotsH - 3 * gap) / 4;
        const int optionH = std::clamp(static_cast<int>(buttonH * 1.4), out.minTargetPx,
                                       std::max(out.minTargetPx, slotH));
        for (int i = 0; i < options; ++i) {
            const bool left = i < 4;
            const int slot = i % 4;
            const int y = slotsTop + slot * (slotH + gap) + (slotH - optionH) / 2;
            const int x = left ? margin : s.width - margin - columnW;
            out.options.push_back({{x, y, columnW, optionH}, "F" + std::to_string(i + 1)});
        }
        placeFace(r, {centreX, margin, centreW, bottom - margin}, out);
    } else {
        const int columns = options <= 4 ? 1 : 2;
        const int rows = (options + columns - 1) / columns;
        const int optionH = static_cast<int>(buttonH * 1.3);
        const int optionW = (s.width - 2 * margin - (columns - 1) * gap) / columns;
        int bottom = utilities.y - gap;
        const int gridTop = bottom - rows * optionH - std::max(0, rows - 1) * gap;
        for (int i = 0; i < options; ++i) {
            const int row = columns == 1 ? i : i / 2;
            const int column = columns == 1 ? 0 : i % 2;
            out.options.push_back({{margin + column * (optionW + gap),
                                    gridTop + row * (optionH + gap), optionW, optionH},
                                   ""});
        }
        bottom = options > 0 ? gridTop - gap : bottom;
        if (r.entryField) {
            out.entry = {margin + s.width / 6, bottom - buttonH, s.width * 2 / 3 - margin, buttonH};
            bottom = out.entry.y - gap;
        }
        out.captions = {margin, bottom - captionsH, s.width - 2 * margin, captionsH};
        placeFace(r, {margin, margin, s.width - 2 * margin, out.captions.y - gap - margin}, out);
    }
    placeUtilities(utilities, gap, out);
    return out;
}

double contrastRatio(Colour a, Colour b) {
    const auto luminance = [](Colour c) {
        const auto linear = [](uint8_t v) {
            const double s = v / 255.0;
            return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
        };
        return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
    };
    const double la = luminance(a);
    const double lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace rosto::ui
