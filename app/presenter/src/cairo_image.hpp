#pragma once

// Between Cairo surfaces and the renderer's RGBA images (Cairo's ARGB32 is native-endian
// premultiplied; everything here is opaque, so a swizzle is enough).

#include <cairo.h>

#include <memory>

#include "rosto/synth/image.hpp"

namespace rosto::presenter {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// ARGB32 unless told; throws when Cairo cannot make it.
Surface makeSurface(int width, int height, cairo_format_t format = CAIRO_FORMAT_ARGB32);
Context makeContext(cairo_surface_t* surface);

// The region (x0, y0, w, h) of `image` as a Cairo surface.
Surface toSurface(const synth::RgbaImage& image, int x0, int y0, int w, int h);
// Prepares a sheet for drawing on (contact sheets, the fidelity sheet): paper-coloured, DejaVu
// Sans (it has the IPA glyphs), dark ink.
void startSheet(cairo_t* cr);

// A whole (opaque) surface as an RGBA image.
synth::RgbaImage toImage(cairo_surface_t* surface);

}  // namespace rosto::presenter
