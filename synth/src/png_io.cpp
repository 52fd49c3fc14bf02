#include "rosto/synth/png_io.hpp"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <system_error>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"

namespace rosto::synth {

namespace {

// `bytes` empty: read the file at `path`; else decode `bytes` (path only names them).
png_image beginRead(const std::filesystem::path& path, std::string_view bytes = {}) {
    std::error_code ec;
    if (bytes.empty() && !std::filesystem::is_regular_file(path, ec)) {
        throw core::InputError(path.string(), 0, "file not found (expected a PNG image)");
    }
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    const bool begun = bytes.empty()
                           ? png_image_begin_read_from_file(&image, path.c_str())
                           : png_image_begin_read_from_memory(&image, bytes.data(), bytes.size());
    if (!begun) {
        const std::string message = image.message;
        png_image_free(&image);
        throw core::InputError(path.string(), 0, "not a readable PNG image (" + message + ")");
    }
    // The header's size, checked before the pixels are allocated: a 100-byte file may claim
    // 30000 x 30000.
    if (image.width > static_cast<png_uint_32>(kMaxImageSide) ||
        image.height > static_cast<png_uint_32>(kMaxImageSide) ||
        static_cast<uint64_t>(image.width) * image.height > kMaxImagePixels) {
        const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
        png_image_free(&image);
        throw core::InputError(path.string(), 0,
                               "the PNG image is " + size + ", larger than the " +
                                   std::to_string(kMaxImageSide) + " pixels a side and " +
                                   std::to_string(kMaxImagePixels / 1'000'000) +
                                   " megapixels this program reads");
    }
    return image;
}

void finishRead(png_image& image, const std::filesystem::path& path, void* buffer) {
    if (!png_image_finish_read(&image, nullptr, buffer, 0, nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw core::InputError(path.string(), 0, "corrupt PNG image (" + message + ")");
    }
}

// The pixels of a begun read, as RGBA.
RgbaImage finishRgba(png_image& image, const std::filesystem::path& path) {
    image.format = PNG_FORMAT_RGBA;
    RgbaImage out(static_cast<int>(image.width), static_cast<int>(image.height));
    finishRead(image, path, out.pixels.data());
    return out;
}

// libpng's description of an image `width` x `height` in `format`, to write.
png_image describe(int width, int height, png_uint_32 format) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(width);
    image.height = static_cast<png_uint_32>(height);
    image.format = format;
    return image;
}

template <typename Image>
void writeImage(const std::filesystem::path& path, const Image& img, png_uint_32 format,
                bool fast) {
    png_image image = describe(img.width, img.height, format);
    image.flags = fast ? PNG_IMAGE_FLAG_FAST : 0;
    core::AtomicFile file(path);
    if (!png_image_write_to_file(&image, file.temporary().c_str(), 0, img.pixels.data(), 0,
                                 nullptr)) {
        throw std::runtime_error("cannot write " + path.string() + ": " + image.message);
    }
    file.commit();
}

}  // namespace

RgbaImage readPngRgba(const std::filesystem::path& path) {
    png_image image = beginRead(path);
    return finishRgba(image, path);
}

RgbaImage decodePngRgba(std::string_view bytes, const std::string& name) {
    if (bytes.empty()) {
        throw core::InputError(name, 0, "empty file (expected a PNG image)");
    }
    png_image image = beginRead(name, bytes);
    return finishRgba(image, name);
}

GreyImage readPngGrey(const std::filesystem::path& path) {
    png_image image = beginRead(path);
    if ((image.format & PNG_FORMAT_FLAG_COLOR) != 0 ||
        (image.format & PNG_FORMAT_FLAG_LINEAR) != 0) {
        png_image_free(&image);
        throw core::InputError(path.string(), 0,
                               "expected an 8-bit greyscale PNG (grey value = opacity)");
    }
    image.format = PNG_FORMAT_GRAY;
    GreyImage out(static_cast<int>(image.width), static_cast<int>(image.height));
    finishRead(image, path, out.pixels.data());
    return out;
}

void writePng(const std::filesystem::path& path, const RgbaImage& image,
              PngCompression compression) {
    const bool fast = compression == PngCompression::Fast;
    bool opaque = true;
    for (size_t i = 3; i < image.pixels.size() && opaque; i += 4) {
        opaque = image.pixels[i] == 255;
    }
    if (!opaque || fast) {
        writeImage(path, image, PNG_FORMAT_RGBA, fast);
        return;
    }
    // An opaque image loses nothing without its alpha channel and takes less room on disk.
    struct Rgb {
        int width, height;
        std::vector<uint8_t> pixels;
    } rgb{image.width, image.height, {}};
    rgb.pixels.reserve(image.pixels.size() / 4 * 3);
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        rgb.pixels.insert(rgb.pixels.end(), image.pixels.begin() + static_cast<long>(i),
                          image.pixels.begin() + static_cast<long>(i) + 3);
    }
    writeImage(path, rgb, PNG_FORMAT_RGB, false);
}

std::string encodePng(const RgbaImage& img) {
    png_image image = describe(img.width, img.height, PNG_FORMAT_RGBA);
    png_alloc_size_t size = 0;  // asked first, then written
    if (!png_image_write_to_memory(&image, nullptr, &size, 0, img.pixels.data(), 0, nullptr)) {
        throw std::runtime_error(std::string("cannot encode a PNG: ") + image.message);
    }
    std::string bytes(size, '\0');
    if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, img.pixels.data(), 0, nullptr)) {
        throw std::runtime_error(std::string("cannot encode a PNG: ") + image.message);
    }
    bytes.resize(size);
    return bytes;
}

void writePng(const std::filesystem::path& path, const GreyImage& image) {
    writeImage(path, image, PNG_FORMAT_GRAY, false);
}

}  // namespace rosto::synth
