// Photos: SDL2_image decodes, libexif reads the orientation tag.

#include <SDL.h>
#include <SDL_image.h>
#include <libexif/exif-data.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/image_header.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::ui {

namespace {

constexpr size_t kMaxPhotoBytes = 64u << 20;
constexpr long long kMaxPixels = 64'000'000;

// The orientation tag of the EXIF block in `bytes` (a JPEG's APP1), 1 without one.
int exifOrientationOf(const std::string& bytes) {
    std::unique_ptr<ExifData, decltype(&exif_data_unref)> exif(
        exif_data_new_from_data(reinterpret_cast<const unsigned char*>(bytes.data()),
                                static_cast<unsigned int>(bytes.size())),
        exif_data_unref);
    if (!exif) {
        return 1;
    }
    ExifEntry* entry = exif_data_get_entry(exif.get(), EXIF_TAG_ORIENTATION);
    if (entry == nullptr || entry->format != EXIF_FORMAT_SHORT || entry->components < 1) {
        return 1;
    }
    const int value = exif_get_short(entry->data, exif_data_get_byte_order(exif.get()));
    return value >= 1 && value <= 8 ? value : 1;
}

// SDL and SDL2_image keep process-wide state (decoders loaded on first use, a cache of pixel
// formats); the photo builder reads photos on several threads, so their calls take turns.
std::mutex& sdlImageMutex() {
    static std::mutex m;
    return m;
}

synth::RgbaImage decode(const std::string& bytes, const std::filesystem::path& file) {
    const std::lock_guard<std::mutex> lock(sdlImageMutex());
    static bool initialised = false;
    if (!initialised) {
        IMG_Init(IMG_INIT_JPG | IMG_INIT_PNG);
        initialised = true;
    }
    SDL_RWops* rw = SDL_RWFromConstMem(bytes.data(), static_cast<int>(bytes.size()));
    SDL_Surface* decoded = rw != nullptr ? IMG_Load_RW(rw, 1) : nullptr;
    if (decoded == nullptr) {
        throw core::InputError(
            file.string(), 0,
            std::string("not a photo that can be read (JPEG or PNG expected): ") + IMG_GetError());
    }
    std::unique_ptr<SDL_Surface, decltype(&SDL_FreeSurface)> owned(decoded, SDL_FreeSurface);
    if (static_cast<long long>(decoded->w) * decoded->h > kMaxPixels) {
        throw core::InputError(file.string(), 0,
                               "the photo is " + std::to_string(decoded->w) + "x" +
                                   std::to_string(decoded->h) + "; at most 64 megapixels are read");
    }
    std::unique_ptr<SDL_Surface, decltype(&SDL_FreeSurface)> rgba(
        SDL_ConvertSurfaceFormat(decoded, SDL_PIXELFORMAT_ABGR8888, 0), SDL_FreeSurface);
    if (!rgba) {
        throw core::InputError(file.string(), 0, std::string("cannot convert: ") + SDL_GetError());
    }
    synth::RgbaImage image(rgba->w, rgba->h);
    for (int y = 0; y < rgba->h; ++y) {
        std::memcpy(image.at(0, y), static_cast<const uint8_t*>(rgba->pixels) + y * rgba->pitch,
                    static_cast<size_t>(rgba->w) * 4);
    }
    return image;
}

}  // namespace

synth::RgbaImage uprightByExif(const synth::RgbaImage& in, int orientation) {
    if (orientation < 2 || orientation > 8) {
        return in;
    }
    // Each tag as a transpose, then mirrors along the stored image's axes (TIFF 6.0, tag 274).
    struct Turn {
        bool transpose, mirrorX, mirrorY;
    };
    static constexpr Turn kTurns[9] = {{},
                                       {false, false, false},  // 1: as stored
                                       {false, true, false},   // 2: mirrored
                                       {false, true, true},    // 3: upside down
                                       {false, false, true},   // 4: mirrored, upside down
                                       {true, false, false},   // 5: transposed
                                       {true, false, true},    // 6: turn 90° clockwise
                                       {true, true, true},     // 7: transversed
                                       {true, true, false}};   // 8: turn 90° anticlockwise
    const Turn turn = kTurns[orientation];
    synth::RgbaImage out(turn.transpose ? in.height : in.width,
                         turn.transpose ? in.width : in.height);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            const int u = turn.transpose ? y : x;
            const int v = turn.transpose ? x : y;
            std::memcpy(
                out.at(x, y),
                in.at(turn.mirrorX ? in.width - 1 - u : u, turn.mirrorY ? in.height - 1 - v : v),
                4);
        }
    }
    return out;
}

Photo loadPhoto(const std::filesystem::path& file) {
    const std::string bytes = core::readFile(file, kMaxPhotoBytes);
    const auto [declaredW, declaredH] = core::declaredImageSize(bytes);
    if (declaredW <= 0 || declaredH <= 0) {  // other formats are not read: their size is unchecked
        throw core::InputError(file.string(), 0,
                               "not a photo that can be read (JPEG or PNG expected)");
    }
    if (declaredW * declaredH > kMaxPixels) {
        throw core::InputError(file.string(), 0,
                               "the photo says it is " + std::to_string(declaredW) + "x" +
                                   std::to_string(declaredH) + "; at most 64 megapixels are read");
    }
    synth::RgbaImage image = decode(bytes, file);
    Photo photo;
    photo.exifOrientation = exifOrientationOf(bytes);
    photo.image = uprightByExif(image, photo.exifOrientation);
    return photo;
}

namespace {

// An SDL_RWops that appends what is written to a string (SDL's memory streams have a fixed size).
size_t appendToString(SDL_RWops* rw, const void* data, size_t size, size_t count) {
    static_cast<std::string*>(rw->hidden.unknown.data1)
        ->append(static_cast<const char*>(data), size * count);
    return count;
}

}  // namespace

std::string encodeJpeg(const synth::RgbaImage& image, int quality) {
    if (image.width <= 0 || image.height <= 0) {
        throw std::invalid_argument("encodeJpeg: empty image");
    }
    const std::lock_guard<std::mutex> lock(sdlImageMutex());
    // SDL reads the pixels in place; the surface never writes to them.
    std::unique_ptr<SDL_Surface, decltype(&SDL_FreeSurface)> surface(
        SDL_CreateRGBSurfaceWithFormatFrom(const_cast<uint8_t*>(image.pixels.data()), image.width,
                                           image.height, 32, image.width * 4,
                                           SDL_PIXELFORMAT_ABGR8888),
        SDL_FreeSurface);
    std::string bytes;
    std::unique_ptr<SDL_RWops, decltype(&SDL_FreeRW)> rw(SDL_AllocRW(), SDL_FreeRW);
    if (!surface || !rw) {
        throw std::runtime_error(std::string("encodeJpeg: ") + SDL_GetError());
    }
    rw->type = SDL_RWOPS_UNKNOWN;
    rw->hidden.unknown.data1 = &bytes;
    rw->write = appendToString;
    rw->size = [](SDL_RWops*) -> Sint64 { return -1; };
    rw->seek = [](SDL_RWops*, Sint64, int) -> Sint64 { return -1; };
    rw->read = [](SDL_RWops*, void*, size_t, size_t) -> size_t { return 0; };
    rw->close = [](SDL_RWops*) { return 0; };
    if (IMG_SaveJPG_RW(surface.get(), rw.get(), 0, std::clamp(quality, 1, 100)) != 0) {
        throw std::runtime_error(std::string("encodeJpeg: ") + IMG_GetError());
    }
    return bytes;
}

}  // namespace rosto::ui
