// The contact sheet: Cairo draws the grid and the IPA labels (DejaVu Sans has the glyphs).

#include "rosto/presenter/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cairo_image.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::presenter {

namespace {

// `text` in lines no wider than `width` at `size` in DejaVu Sans, broken at spaces.
std::vector<std::string> wrapped(const std::string& text, double width, double size) {
    std::vector<std::string> lines;
    if (text.empty()) {
        return lines;
    }
    const Surface scratch = makeSurface(1, 1);
    const Context cr = makeContext(scratch.get());
    cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr.get(), size);
    std::string line;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t end = std::min(text.find(' ', start), text.size());
        const std::string word = text.substr(start, end - start);
        const std::string candidate = line.empty() ? word : line + " " + word;
        cairo_text_extents_t extents;
        cairo_text_extents(cr.get(), candidate.c_str(), &extents);
        if (extents.x_advance > width && !line.empty()) {
            lines.push_back(line);
            line = word;
        } else {
            line = candidate;
        }
        start = end + 1;
    }
    lines.push_back(line);
    return lines;
}

// Where a cell stands on the sheet and what part of the face it shows.
struct Cell {
    double x, y, scale;
    int regionX, regionY;
};

// The opening's edge and the anchors of viseme `v` over its cell.
void markOpeningAndAnchors(cairo_t* cr, const synth::ImageBase& base, synth::VisemeId v,
                           const Cell& at) {
    // the opening's edge: marked pixels (α < 128) beside unmarked ones, so that whoever
    // checks a photo session sees where dlib put the inner lips
    const synth::RgbaImage& key = base.mouths[v].image;
    const auto marked = [&](int px, int py) {
        return px >= 0 && py >= 0 && px < key.width && py < key.height && key.at(px, py)[3] < 128;
    };
    cairo_set_source_rgb(cr, 0.1, 0.8, 0.25);
    for (int py = 0; py < key.height; ++py) {
        for (int px = 0; px < key.width; ++px) {
            if (marked(px, py) && !(marked(px - 1, py) && marked(px + 1, py) &&
                                    marked(px, py - 1) && marked(px, py + 1))) {
                cairo_rectangle(cr, at.x + (px + base.cropX - at.regionX - 0.5) * at.scale,
                                at.y + (py + base.cropY - at.regionY - 0.5) * at.scale,
                                std::max(1.0, at.scale), std::max(1.0, at.scale));
            }
        }
    }
    cairo_fill(cr);
    for (size_t a = 0; a < base.mouths[v].anchors.size(); ++a) {
        const synth::Point2 p = base.mouths[v].anchors[a];
        const bool method = a < base.anchorNames.size() && base.anchorNames[a].size() == 2 &&
                            base.anchorNames[a][0] == 'P';
        const bool border = a < base.anchorNames.size() && base.anchorNames[a][0] == 'E';
        if (border) {
            continue;  // fixed on the crop's edge: the same in every cell
        }
        cairo_set_source_rgb(cr, method ? 0.85 : 0.1, method ? 0.1 : 0.35, method ? 0.1 : 0.9);
        cairo_arc(cr, at.x + (p.x + base.cropX - at.regionX) * at.scale,
                  at.y + (p.y + base.cropY - at.regionY) * at.scale, method ? 3.2 : 2.2, 0,
                  2 * M_PI);
        cairo_fill(cr);
    }
}

}  // namespace

void writeContactSheet(const synth::ImageBase& base, const synth::PhoneticTables& tables,
                       const std::filesystem::path& file, const ContactSheetOptions& options) {
    const int count = static_cast<int>(tables.visemes().size());
    const int columns = 7;
    const int rows = (count + columns - 1) / columns;
    // Show the crop with a margin of face around it, scaled to a fixed cell width.
    const int margin = base.cropWidth() / 8;
    const int regionX = std::max(0, base.cropX - margin);
    const int regionY = std::max(0, base.cropY - margin);
    const int regionW = std::min(base.face.width, base.cropX + base.cropWidth() + margin) - regionX;
    const int regionH =
        std::min(base.face.height, base.cropY + base.cropHeight() + margin) - regionY;
    const double cellW = 220;
    const double scale = cellW / regionW;
    const double cellH = regionH * scale;
    const double labelH = 34;
    const double gap = 10;
    const double titleH = 46;
    const int width = static_cast<int>(columns * (cellW + gap) + gap);
    const double noteSize = 15;
    const std::vector<std::string> noteLines = wrapped(options.note, width - 2 * gap, noteSize);
    const int height = static_cast<int>(titleH + rows * (cellH + labelH + gap) + gap +
                                        static_cast<double>(noteLines.size()) * noteSize * 1.4);

    const Surface sheet = makeSurface(width, height);
    const Context cr = makeContext(sheet.get());
    startSheet(cr.get());
    cairo_set_font_size(cr.get(), 20);
    cairo_move_to(cr.get(), gap, 30);
    const std::string title = base.presenter + " — " + std::to_string(count) + " visemes";
    cairo_show_text(cr.get(), title.c_str());

    synth::Renderer renderer(base);
    synth::RgbaImage frame;
    for (synth::VisemeId v = 0; v < count; ++v) {
        synth::Pose pose;
        pose.from = pose.to = v;
        pose.anchors = base.mouths[v].anchors;
        renderer.renderFrame(pose, frame);
        const Surface cell = toSurface(frame, regionX, regionY, regionW, regionH);
        const int position = tables.visemes()[v].index - 1;
        const double x = gap + (position % columns) * (cellW + gap);
        const double y = titleH + (position / columns) * (cellH + labelH + gap);
        cairo_save(cr.get());
        cairo_translate(cr.get(), x, y);
        cairo_scale(cr.get(), scale, scale);
        cairo_set_source_surface(cr.get(), cell.get(), 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr.get()), CAIRO_FILTER_GOOD);
        cairo_paint(cr.get());
        cairo_restore(cr.get());
        if (options.anchors) {
            markOpeningAndAnchors(cr.get(), base, v, {x, y, scale, regionX, regionY});
        }
        const auto& viseme = tables.visemes()[v];
        const std::string label =
            std::to_string(viseme.index) + "  " +
            (viseme.visemeClass == synth::VisemeClass::Rest ? "# (rest)" : "<" + viseme.name + ">");
        cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
        cairo_set_font_size(cr.get(), 18);
        cairo_move_to(cr.get(), x + 4, y + cellH + 24);
        cairo_show_text(cr.get(), label.c_str());
    }
    cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
    cairo_set_font_size(cr.get(), noteSize);
    double noteY = titleH + rows * (cellH + labelH + gap) + noteSize;
    for (const auto& line : noteLines) {
        cairo_move_to(cr.get(), gap, noteY);
        cairo_show_text(cr.get(), line.c_str());
        noteY += noteSize * 1.4;
    }
    synth::writePng(file, toImage(sheet.get()));
}

}  // namespace rosto::presenter
