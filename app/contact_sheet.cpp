// The contact sheet: Cairo draws the grid and the IPA labels (DejaVu Sans has the glyphs).

#include <cairo.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::app {

namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// Cairo's ARGB32 is native-endian premultiplied; the frames are opaque, so a swizzle is enough.
Surface toCairo(const RgbaImage& image, int x0, int y0, int w, int h) {
    Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
    cairo_surface_flush(s.get());
    unsigned char* data = cairo_image_surface_get_data(s.get());
    const int stride = cairo_image_surface_get_stride(s.get());
    for (int y = 0; y < h; ++y) {
        auto* row = reinterpret_cast<uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
        for (int x = 0; x < w; ++x) {
            const uint8_t* p = image.at(x0 + x, y0 + y);
            row[x] = 0xFF000000u | static_cast<uint32_t>(p[0]) << 16 |
                     static_cast<uint32_t>(p[1]) << 8 | p[2];
        }
    }
    cairo_surface_mark_dirty(s.get());
    return s;
}

}  // namespace

void writeContactSheet(const ImageBase& base, const PhoneticTables& tables,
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

    Surface sheet(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height),
                  cairo_surface_destroy);
    Context cr(cairo_create(sheet.get()), cairo_destroy);
    cairo_set_source_rgb(cr.get(), 0.96, 0.96, 0.95);
    cairo_paint(cr.get());
    cairo_select_font_face(cr.get(), "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
    cairo_set_font_size(cr.get(), 20);
    cairo_move_to(cr.get(), gap, 30);
    const std::string title = base.presenter + " — " + std::to_string(count) + " visemes";
    cairo_show_text(cr.get(), title.c_str());

    Renderer renderer(base);
    RgbaImage frame;
    for (VisemeId v = 0; v < count; ++v) {
        Pose pose;
        pose.from = pose.to = v;
        pose.anchors = base.mouths[v].anchors;
        renderer.renderFrame(pose, frame);
        const Surface cell = toCairo(frame, regionX, regionY, regionW, regionH);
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
            (viseme.visemeClass == VisemeClass::Rest ? "# (rest)" : "<" + viseme.name + ">");
        cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
        cairo_set_font_size(cr.get(), 18);
        cairo_move_to(cr.get(), x + 4, y + cellH + 24);
        cairo_show_text(cr.get(), label.c_str());
    }
    cairo_surface_flush(sheet.get());
    auto temporary = file;
    temporary += ".partial";
    if (cairo_surface_write_to_png(sheet.get(), temporary.c_str()) != CAIRO_STATUS_SUCCESS) {
        std::filesystem::remove(temporary);
        throw std::runtime_error("cannot write " + file.string());
    }
    std::filesystem::rename(temporary, file);
}

}  // namespace rosto::app
