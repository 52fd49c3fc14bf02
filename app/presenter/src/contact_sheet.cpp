// The contact sheet: Cairo draws the grid and the IPA labels (DejaVu Sans has the glyphs).

#include "rosto/presenter/contact_sheet.hpp"

#include <algorithm>
#include <string>

#include "cairo_image.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::presenter {

void writeContactSheet(const synth::ImageBase& base, const synth::PhoneticTables& tables,
                       const std::filesystem::path& file) {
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
    const int height = static_cast<int>(titleH + rows * (cellH + labelH + gap) + gap);

    const Surface sheet = makeSurface(width, height);
    const Context cr = makeContext(sheet.get());
    cairo_set_source_rgb(cr.get(), 0.96, 0.96, 0.95);
    cairo_paint(cr.get());
    cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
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
        const auto& viseme = tables.visemes()[v];
        const std::string label =
            std::to_string(viseme.index) + "  " +
            (viseme.visemeClass == synth::VisemeClass::Rest ? "# (rest)" : "<" + viseme.name + ">");
        cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
        cairo_set_font_size(cr.get(), 18);
        cairo_move_to(cr.get(), x + 4, y + cellH + 24);
        cairo_show_text(cr.get(), label.c_str());
    }
    synth::writePng(file, toImage(sheet.get()));
}

}  // namespace rosto::presenter
