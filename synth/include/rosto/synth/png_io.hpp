#pragma once

// The one adapter between synth and an image file format (libpng's simplified API).

#include <filesystem>

#include "rosto/synth/image.hpp"

namespace rosto {

// Throws InputError naming the file when it is missing or not a readable PNG.
RgbaImage readPngRgba(const std::filesystem::path& path);
// Requires a greyscale PNG (colour type grey, 8 bit): masks are data, not pictures to convert.
GreyImage readPngGrey(const std::filesystem::path& path);

// Writes atomically (temporary file, then rename) so a crash never leaves half a PNG.
void writePng(const std::filesystem::path& path, const RgbaImage& image);
void writePng(const std::filesystem::path& path, const GreyImage& image);

}  // namespace rosto
