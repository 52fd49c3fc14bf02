// The made visemes reviewed (portrait_review.hpp).

#include "portrait_review.hpp"

#include <algorithm>
#include <cmath>

#include "rosto/photo_builder/face_proportions.hpp"
#include "rosto/photo_builder/session.hpp"

namespace rosto::photo_builder {

namespace {

double luma(const uint8_t* p) {
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

// The mean gradient magnitude of `image`'s luma over the pixels `where` picks.
template <typename Where>
double meanGradient(const synth::RgbaImage& image, Where where) {
    double sum = 0;
    long n = 0;
    for (int y = 1; y + 1 < image.height; ++y) {
        for (int x = 1; x + 1 < image.width; ++x) {
            if (!where(x, y)) {
                continue;
            }
            const double gx = luma(image.at(x + 1, y)) - luma(image.at(x - 1, y));
            const double gy = luma(image.at(x, y + 1)) - luma(image.at(x, y - 1));
            sum += std::hypot(gx, gy) / 2;
            ++n;
        }
    }
    return n > 0 ? sum / double(n) : 0;
}

}  // namespace

MadeReview reviewMadeVisemes(const synth::ImageBase& base, const std::vector<Registered>& made,
                             double iod, const LandmarkDetector& detector) {
    MadeReview review;
    const BaseFaces faces = facesOf(base);
    // the skin: the band just outside the mask on the rest face, where nothing was made
    const auto outsideBand = [&](int x, int y) {
        const int cx = x - base.cropX, cy = y - base.cropY;
        if (cx < 2 || cy < 2 || cx >= base.mask.width - 2 || cy >= base.mask.height - 2) {
            return false;
        }
        return base.mask.at(cx, cy) == 0 && base.mask.at(cx + 2, cy) + base.mask.at(cx - 2, cy) +
                                                    base.mask.at(cx, cy + 2) +
                                                    base.mask.at(cx, cy - 2) >
                                                0;
    };
    // the mask's edge: where it starts to fade, on each made face
    const auto edge = [&](int x, int y) {
        const int cx = x - base.cropX, cy = y - base.cropY;
        if (cx < 0 || cy < 0 || cx >= base.mask.width || cy >= base.mask.height) {
            return false;
        }
        const uint8_t a = base.mask.at(cx, cy);
        return a > 0 && a < 64;
    };
    review.skinGradient = meanGradient(faces.rest, outsideBand);
    for (size_t v = 0; v < faces.visemes.size() && v < made.size(); ++v) {
        VisemeReview r;
        r.seam = meanGradient(faces.visemes[v], edge);
        const auto found = detector.detect(faces.visemes[v]);
        if (!found.empty() && iod > 0) {
            const auto& p = found[0].points;
            const auto& want = made[v].points;
            r.found = true;
            using namespace dlib68;
            const auto opening = [](const Landmarks& m) {
                return m[kInnerLower[1]].y - m[kInnerUpper[1]].y;
            };
            const auto width = [](const Landmarks& m) {
                return std::hypot(m[kMouthRight].x - m[kMouthLeft].x,
                                  m[kMouthRight].y - m[kMouthLeft].y);
            };
            r.openingError = (opening(p) - opening(want)) / iod;
            r.widthError = (width(p) - width(want)) / iod;
        }
        review.visemes.push_back(r);
    }
    return review;
}

void reportReview(const MadeReview& review, const synth::PhoneticTables& tables,
                  BuildReport& report) {
    double opening = 0, width = 0, worstOpening = 0, worstWidth = 0, worstSeam = 0;
    size_t found = 0, worstO = 0, worstW = 0, worstS = 0;
    for (size_t v = 0; v < review.visemes.size(); ++v) {
        const VisemeReview& r = review.visemes[v];
        if (r.seam > worstSeam) {
            worstSeam = r.seam, worstS = v;
        }
        if (!r.found) {
            continue;
        }
        ++found;
        opening += std::abs(r.openingError), width += std::abs(r.widthError);
        if (std::abs(r.openingError) > std::abs(worstOpening)) {
            worstOpening = r.openingError, worstO = v;
        }
        if (std::abs(r.widthError) > std::abs(worstWidth)) {
            worstWidth = r.widthError, worstW = v;
        }
    }
    const auto name = [&](size_t v) {
        return visemeLabel(tables, static_cast<synth::VisemeId>(v));
    };
    for (size_t v = 0; v < review.visemes.size() && v + 1 < report.photos.size(); ++v) {
        const VisemeReview& r = review.visemes[v];
        add(report.photos[v + 1], Severity::Note,
            r.found ? format("dlib on the made face: the opening %+.3f, the width %+.3f eye "
                             "distances from what was asked; the mask's edge %.1f",
                             r.openingError, r.widthError, r.seam)
                    : format("dlib finds no face on the made face; the mask's edge %.1f", r.seam));
    }
    if (found > 0) {
        report.general.push_back(
            {Severity::Note, "dlib on the made visemes (" + std::to_string(found) + " of " +
                                 std::to_string(review.visemes.size()) + " found): " +
                                 format("the opening off by %.3f eye distances on average, ",
                                        opening / double(found)) +
                                 format("at worst %+.3f (", worstOpening) + name(worstO) + "); " +
                                 format("the width by %.3f, ", width / double(found)) +
                                 format("at worst %+.3f (", worstWidth) + name(worstW) + ")"});
    }
    report.general.push_back(
        {worstSeam > 1.5 * review.skinGradient + 1 ? Severity::Warning : Severity::Note,
         format("the mask's edge: a gradient of %.1f at worst (", worstSeam) + name(worstS) +
             format("), the skin's own %.1f", review.skinGradient)});
}

}  // namespace rosto::photo_builder
