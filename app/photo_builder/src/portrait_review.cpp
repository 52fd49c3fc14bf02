// The made visemes reviewed (portrait_review.hpp).

#include "portrait_review.hpp"

#include <algorithm>
#include <cmath>

#include "face_geometry.hpp"
#include "photo_ops.hpp"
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

// Of the pixels of `image` inside the opening `inner`, the brightest quarter: its mean luma and
// its mean chroma; false when the opening has too few pixels to tell.
bool brightestQuarter(const synth::RgbaImage& image, const synth::Contour& inner, double& luminance,
                      double& chroma) {
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& q : inner) {
        x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x),
        y1 = std::max(y1, q.y);
    }
    std::vector<std::pair<double, double>> inside;  // luma, chroma
    for (int y = std::max(0, int(y0)); y <= std::min(image.height - 1, int(y1)); ++y) {
        for (int x = std::max(0, int(x0)); x <= std::min(image.width - 1, int(x1)); ++x) {
            if (synth::insideContour(inner, {x + 0.5, y + 0.5})) {
                const uint8_t* p = image.at(x, y);
                inside.push_back(
                    {luma(p), double(std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}))});
            }
        }
    }
    const size_t take = inside.size() / 4;
    if (take < 4) {
        return false;
    }
    std::partial_sort(inside.begin(), inside.begin() + long(take), inside.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    luminance = chroma = 0;
    for (size_t i = 0; i < take; ++i) {
        luminance += inside[i].first / double(take), chroma += inside[i].second / double(take);
    }
    return true;
}

}  // namespace

Box chinBox(const Landmarks& f) {
    using namespace dlib68;
    const double iod = geometry::interOcular(f);
    const double mid = (f[kLowerLipBottom].x + f[kChin].x) / 2;
    return clampedBox(mid - 0.3 * iod, f[kLowerLipBottom].y + 0.08 * iod, mid + 0.3 * iod,
                      f[kChin].y - 0.08 * iod, 1 << 20, 1 << 20);
}

namespace {

// The chin's sharpness in `image`.
double chinSharpness(const synth::RgbaImage& image, const Landmarks& face) {
    const Box b = chinBox(face);
    return ops::laplacianVariance(image, b.x, b.y, b.w, b.h);
}

}  // namespace

MadeReview reviewMadeVisemes(const synth::ImageBase& base, const std::vector<Registered>& made,
                             const Landmarks& portrait, double cheekLuma, double iod,
                             const LandmarkDetector* detector) {
    MadeReview review;
    review.dlibRun = detector != nullptr;
    review.cheekLuma = cheekLuma;
    const BaseFaces faces = facesOf(base);
    const double chinOfPortrait = chinSharpness(base.face, portrait);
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
        // the teeth where the mouth is open (a closed one shows only the lips' line)
        const Landmarks& asked = made[v].points;
        const bool open = asked[dlib68::kInnerLower[1]].y - asked[dlib68::kInnerUpper[1]].y > 1.5;
        if (double l = 0, c = 0;
            open && review.cheekLuma > 0 &&
            brightestQuarter(faces.visemes[v], geometry::innerLipContour(made[v].points), l, c)) {
            r.teethCheek = l / review.cheekLuma, r.teethChroma = c;
        }
        if (chinOfPortrait > 0) {
            r.chinSharpness = chinSharpness(faces.visemes[v], made[v].points) / chinOfPortrait;
        }
        const auto found =
            detector ? detector->detect(faces.visemes[v]) : std::vector<FaceLandmarks>{};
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
        std::string note =
            r.found ? format(
                          "dlib on the made face: the opening %+.3f, the width "
                          "%+.3f eye distances from what was asked",
                          r.openingError, r.widthError)
                    : std::string(review.dlibRun ? "dlib finds no face on the made face" : "");
        const auto then = [&](const std::string& part) {
            note += (note.empty() ? "" : "; ") + part;
        };
        if (r.teethCheek >= 0) {
            then(format("the opening's brightest quarter %.2f of the cheeks' luma, chroma %.0f",
                        r.teethCheek, r.teethChroma));
        }
        if (r.chinSharpness >= 0) {
            then(format("the chin %.0f%% of the portrait's sharpness", 100 * r.chinSharpness));
        }
        then(format("the mask's edge %.1f", r.seam));
        add(report.photos[v + 1], Severity::Note, note);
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
    reportPhotoMeasures(review, tables, report);
}

void reportPhotoMeasures(const MadeReview& review, const synth::PhoneticTables& tables,
                         BuildReport& report) {
    // the teeth where a real mouth shows them most: the open front vowels and [a]
    double teeth = 0, chroma = 0, worstTeeth = 1e9;
    size_t teethSeen = 0, worstT = 0;
    for (const char* open : {"a", "e", "ɛ", "i1"}) {
        const auto v = tables.findViseme(open);
        if (!v || size_t(*v) >= review.visemes.size()) {
            continue;
        }
        const VisemeReview& r = review.visemes[size_t(*v)];
        if (r.teethCheek < 0) {
            continue;
        }
        teeth += r.teethCheek, chroma += r.teethChroma, ++teethSeen;
        if (r.teethCheek < worstTeeth) {
            worstTeeth = r.teethCheek, worstT = size_t(*v);
        }
    }
    double chin = 0, worstChin = 1e9;
    size_t chinSeen = 0, worstC = 0;
    for (size_t v = 0; v < review.visemes.size(); ++v) {
        if (const double c = review.visemes[v].chinSharpness; c >= 0) {
            chin += c, ++chinSeen;
            if (c < worstChin) {
                worstChin = c, worstC = v;
            }
        }
    }
    const auto name = [&](size_t v) {
        return visemeLabel(tables, static_cast<synth::VisemeId>(v));
    };
    std::string line = "measures on the photo:";
    if (teethSeen > 0) {
        line += format(
                    " the teeth (the opening's brightest quarter in a e ɛ i1) %.2f of the "
                    "cheeks' luma, at worst %.2f (",
                    teeth / double(teethSeen), worstTeeth) +
                name(worstT) + format("), chroma %.0f;", chroma / double(teethSeen));
    }
    if (chinSeen > 0) {
        line += format(" the chin %.0f%% of the portrait's sharpness, at worst %.0f%% (",
                       100 * chin / double(chinSeen), 100 * worstChin) +
                name(worstC) + ")";
    }
    report.general.push_back({Severity::Note, line});
    if (teethSeen > 0 && worstTeeth < kTeethOverCheek) {
        report.general.push_back(
            {Severity::Warning,
             format("the teeth are dark: in ", 0) + name(worstT) +
                 format(" the opening's brightest quarter is %.2f of the cheeks' luma (real "
                        "mouths: 1.45-1.8, under %.2f looks like a dark band)",
                        worstTeeth, kTeethOverCheek)});
    }
    if (chinSeen > 0 && worstChin < kChinSharpnessKept) {
        report.general.push_back(
            {Severity::Warning,
             format("the mouth goes soft when it speaks: the chin of ", 0) + name(worstC) +
                 format(" keeps %.0f%% of the portrait's sharpness (at least %.0f%% wanted)",
                        100 * worstChin, 100 * kChinSharpnessKept)});
    }
}

}  // namespace rosto::photo_builder
