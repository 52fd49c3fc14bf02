// The one translation unit that includes dlib (it compiles slowly and needs much memory).

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "rosto/core/error.hpp"
#include "rosto/photo_builder/landmarks.hpp"

namespace rosto::photo_builder {

namespace {

constexpr long kSearchAtMostPx = 1600;  // the longer side the detector searches
constexpr long kSearchAtLeastPx = 800;  // smaller photos are searched at twice their size

dlib::array2d<dlib::rgb_pixel> toDlib(const synth::RgbaImage& image) {
    dlib::array2d<dlib::rgb_pixel> out(image.height, image.width);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const uint8_t* p = image.at(x, y);
            out[y][x] = dlib::rgb_pixel(p[0], p[1], p[2]);
        }
    }
    return out;
}

}  // namespace

struct LandmarkDetector::Impl {
    dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
    dlib::shape_predictor predictor;
};

LandmarkDetector::LandmarkDetector(const std::filesystem::path& model)
    : impl_(std::make_unique<Impl>()) {
    std::ifstream in(model, std::ios::binary);
    if (!in) {
        throw core::InputError(model.string(), 0,
                               "the 68-point landmark model is missing (Debian: apt install "
                               "libdlib-data)");
    }
    try {
        dlib::deserialize(impl_->predictor, in);
    } catch (const std::exception& e) {
        throw core::InputError(model.string(), 0,
                               std::string("not a dlib shape predictor: ") + e.what());
    }
    if (impl_->predictor.num_parts() != kLandmarks) {
        throw core::InputError(model.string(), 0,
                               "a shape predictor of " +
                                   std::to_string(impl_->predictor.num_parts()) +
                                   " points; the 68-point model is needed");
    }
}

LandmarkDetector::~LandmarkDetector() = default;

std::vector<FaceLandmarks> LandmarkDetector::detect(const synth::RgbaImage& photo) const {
    if (photo.width < 16 || photo.height < 16) {
        return {};
    }
    const dlib::array2d<dlib::rgb_pixel> full = toDlib(photo);
    const long longer = std::max(photo.width, photo.height);
    double scale = 1;  // search pixels per photo pixel
    if (longer < kSearchAtLeastPx) {
        scale = 2;
    } else if (longer > kSearchAtMostPx) {
        scale = static_cast<double>(kSearchAtMostPx) / static_cast<double>(longer);
    }
    // The detector keeps scratch state while it scans: a copy per call makes detect() safe to
    // call from several threads (the shape predictor is read-only).
    dlib::frontal_face_detector scanner = impl_->detector;
    std::vector<dlib::rectangle> found;
    if (scale == 1) {
        found = scanner(full);
    } else {
        dlib::array2d<dlib::rgb_pixel> search(std::lround(photo.height * scale),
                                              std::lround(photo.width * scale));
        dlib::resize_image(full, search);
        found = scanner(search);
    }
    std::vector<FaceLandmarks> faces;
    for (const auto& r : found) {
        const auto back = [scale](long v) { return std::lround(static_cast<double>(v) / scale); };
        const dlib::rectangle box(back(r.left()), back(r.top()), back(r.right()), back(r.bottom()));
        const dlib::full_object_detection shape = impl_->predictor(full, box);
        FaceLandmarks f;
        f.left = static_cast<double>(box.left());
        f.top = static_cast<double>(box.top());
        f.width = static_cast<double>(box.width());
        f.height = static_cast<double>(box.height());
        for (int i = 0; i < kLandmarks; ++i) {
            const dlib::point p = shape.part(static_cast<unsigned long>(i));
            f.points[static_cast<size_t>(i)] = {static_cast<double>(p.x()),
                                                static_cast<double>(p.y())};
        }
        faces.push_back(f);
    }
    std::sort(faces.begin(), faces.end(), [](const FaceLandmarks& a, const FaceLandmarks& b) {
        return a.width * a.height > b.width * b.height;
    });
    return faces;
}

}  // namespace rosto::photo_builder
