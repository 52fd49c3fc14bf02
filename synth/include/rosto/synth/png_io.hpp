#pragma once

// The one adapter between synth and an image file format (libpng's simplified API).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "rosto/synth/image.hpp"

namespace rosto::synth {

// The largest PNG image read: a side and a pixel count (an image base's face is well below).
inline constexpr int kMaxImageSide = 8192;
inline constexpr uint64_t kMaxImagePixels = 40'000'000;

// Throws InputError naming the file when it is missing or not a readable PNG.
RgbaImage readPngRgba(const std::filesystem::path& path);

// The same from a PNG file's bytes; `name` is the source named in errors.
RgbaImage decodePngRgba(std::string_view bytes, const std::string& name);
// Requires a greyscale PNG (colour type grey, 8 bit): masks are data, not pictures to convert.
GreyImage readPngGrey(const std::filesystem::path& path);

enum class PngCompression { Small, Fast };

// Writes atomically (temporary file, then rename) so a crash never leaves half a PNG. Fast
// trades file size for speed (rendered frames); Small is for files that are kept.
void writePng(const std::filesystem::path& path, const RgbaImage& image,
              PngCompression compression = PngCompression::Small);
void writePng(const std::filesystem::path& path, const GreyImage& image);
// The PNG file's bytes, in memory (for pages that carry their pictures inline).
std::string encodePng(const RgbaImage& image);

}  // namespace rosto::synth
