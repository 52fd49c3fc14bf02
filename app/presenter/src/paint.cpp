#include "paint.hpp"

namespace rosto::presenter::paint {

namespace {

void addStops(cairo_pattern_t* p, std::initializer_list<Stop> stops) {
    for (const auto& s : stops) {
        cairo_pattern_add_color_stop_rgba(p, s.at, s.c.r, s.c.g, s.c.b, s.a);
    }
}

}  // namespace

void fillRadial(cairo_t* cr, double x, double y, double r0, double r1,
                std::initializer_list<Stop> stops, double fx, double fy) {
    cairo_pattern_t* p = cairo_pattern_create_radial(x + fx, y + fy, r0, x, y, r1);
    addStops(p, stops);
    cairo_set_source(cr, p);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(p);
}

void fillLinear(cairo_t* cr, double x0, double y0, double x1, double y1,
                std::initializer_list<Stop> stops) {
    cairo_pattern_t* p = cairo_pattern_create_linear(x0, y0, x1, y1);
    addStops(p, stops);
    cairo_set_source(cr, p);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(p);
}

void softSpot(cairo_t* cr, double x, double y, double rx, double ry, Rgb c, double alpha) {
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_scale(cr, rx, ry);
    cairo_new_path(cr);
    cairo_arc(cr, 0, 0, 1, 0, 2 * kPi);
    cairo_pattern_t* p = cairo_pattern_create_radial(0, 0, 0, 0, 0, 1);
    addStops(p, {{0, c, alpha}, {0.55, c, alpha * 0.55}, {1, c, 0}});
    cairo_set_source(cr, p);
    cairo_fill(cr);
    cairo_pattern_destroy(p);
    cairo_restore(cr);
}

}  // namespace rosto::presenter::paint
