#pragma once

// Photos from cameras and phones (JPEG, PNG), decoded with SDL2_image and turned upright by
// their EXIF orientation (libexif): phones store a portrait as a landscape image with a tag that
// says how to turn it. SDL-free: the photo builder decodes through here.

#include <filesystem>
#include <string>

#include "rosto/synth/image.hpp"

namespace rosto::ui {

struct Photo {
    synth::RgbaImage image;   // upright
    int exifOrientation = 1;  // as stored in the file (1-8; 1 when there is no tag)
};

// Refuses (core::InputError naming the file) what is not a JPEG or PNG it can decode (other
// formats SDL2_image knows are refused too), files over 64 MB and images over 64 megapixels
// (checked from the file's header, before decoding).
Photo loadPhoto(const std::filesystem::path& file);

// `image` turned as EXIF orientation `orientation` says (1-8, the TIFF tag's values: 6 = turn
// 90° clockwise to view, 8 = 90° anticlockwise, 3 = 180°, 2/4/5/7 the mirrored forms);
// anything else leaves it as it is.
synth::RgbaImage uprightByExif(const synth::RgbaImage& image, int orientation);

// The JPEG file's bytes (quality 1-100), in memory: thumbnails for pages that carry their
// pictures inline, far smaller than PNG for photos.
std::string encodeJpeg(const synth::RgbaImage& image, int quality = 85);

}  // namespace rosto::ui
