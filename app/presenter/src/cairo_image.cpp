#include "cairo_image.hpp"

#include <cstdint>
#include <stdexcept>

namespace rosto::presenter {

Surface makeSurface(int width, int height, cairo_format_t format) {
    Surface s(cairo_image_surface_create(format, width, height), cairo_surface_destroy);
    if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) {
        throw std::runtime_error("cannot create a " + std::to_string(width) + "x" +
                                 std::to_string(height) + " drawing surface");
    }
    return s;
}

Context makeContext(cairo_surface_t* surface) {
    return Context(cairo_create(surface), cairo_destroy);
}

Surface toSurface(const synth::RgbaImage& image, int x0, int y0, int w, int h) {
    Surface s = makeSurface(w, h);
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

synth::RgbaImage toImage(cairo_surface_t* surface) {
    cairo_surface_flush(surface);
    const int width = cairo_image_surface_get_width(surface);
    const int height = cairo_image_surface_get_height(surface);
    synth::RgbaImage image(width, height);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < height; ++y) {
        const auto* row =
            reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
        for (int x = 0; x < width; ++x) {
            uint8_t* p = image.at(x, y);
            p[0] = static_cast<uint8_t>(row[x] >> 16);
            p[1] = static_cast<uint8_t>(row[x] >> 8);
            p[2] = static_cast<uint8_t>(row[x]);
            p[3] = 255;
        }
    }
    return image;
}

void startSheet(cairo_t* cr) {
    cairo_set_source_rgb(cr, 0.96, 0.96, 0.95);
    cairo_paint(cr);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
}

}  // namespace rosto::presenter
