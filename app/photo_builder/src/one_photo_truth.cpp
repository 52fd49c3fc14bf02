// The one-portrait presenter against the drawing (one_photo_truth.hpp).

#include "rosto/photo_builder/one_photo_truth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "portrait_geometry.hpp"
#include "rosto/core/error.hpp"
#include "rosto/photo_builder/face_proportions.hpp"
#include "rosto/photo_builder/portrait.hpp"
#include "rosto/photo_builder/session.hpp"
#include "rosto/presenter/mouth_geometry.hpp"
#include "rosto/presenter/presenter.hpp"
#include "rosto/synth/png_io.hpp"

namespace rosto::photo_builder {

namespace {

using synth::Point2;

double segmentDistance(Point2 p, Point2 a, Point2 b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len = dx * dx + dy * dy;
    const double t =
        len > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len, 0.0, 1.0) : 0;
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// The made outer lip points' mean distance to the drawn outer contour of the posture.
double contourDistance(const Landmarks& made, const presenter::Posture& posture) {
    constexpr int kSteps = 200;
    std::vector<Point2> upper, lower;
    for (int i = 0; i <= kSteps; ++i) {
        const double u = -1 + 2.0 * i / kSteps;
        upper.push_back(presenter::outerLipPoint(posture, u, true));
        lower.push_back(presenter::outerLipPoint(posture, u, false));
    }
    const auto nearest = [](Point2 p, const std::vector<Point2>& line) {
        double best = 1e18;
        for (size_t i = 0; i + 1 < line.size(); ++i) {
            best = std::min(best, segmentDistance(p, line[i], line[i + 1]));
        }
        return best;
    };
    double sum = 0;
    for (size_t i = 48; i <= 59; ++i) {
        const bool onUpper = i <= 54;
        sum += std::min(nearest(made[i], onUpper ? upper : lower),
                        i == 48 || i == 54 ? nearest(made[i], lower) : 1e18);
    }
    return sum / 12;
}

// PSNR of `made` (whose (0, 0) is at (ox, oy) of `drawn`) against `drawn` over the drawing's mask.
double psnrInMask(const synth::RgbaImage& made, int ox, int oy, const synth::RgbaImage& drawn,
                  const synth::ImageBase& truth) {
    double squares = 0, weight = 0;
    for (int y = 0; y < truth.mask.height; ++y) {
        for (int x = 0; x < truth.mask.width; ++x) {
            const double w = truth.mask.at(x, y) / 255.0;
            const int tx = truth.cropX + x, ty = truth.cropY + y;
            const int mx = tx - ox, my = ty - oy;
            if (w <= 0 || mx < 0 || my < 0 || mx >= made.width || my >= made.height) {
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const double d = double(made.at(mx, my)[c]) - double(drawn.at(tx, ty)[c]);
                squares += w * d * d;
            }
            weight += 3 * w;
        }
    }
    const double mse = weight > 0 ? squares / weight : 0;
    return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99;
}

void paste(synth::RgbaImage& sheet, const synth::RgbaImage& part, int x0, int y0) {
    for (int y = 0; y < part.height && y0 + y < sheet.height; ++y) {
        for (int x = 0; x < part.width && x0 + x < sheet.width; ++x) {
            std::copy(part.at(x, y), part.at(x, y) + 3, sheet.at(x0 + x, y0 + y));
            sheet.at(x0 + x, y0 + y)[3] = 255;
        }
    }
}

}  // namespace

// The sheet: the four worst, made | drawn | difference x4, over the drawing's crop.
void worstSheet(const BaseFaces& made, const BaseFaces& drawn, const synth::ImageBase& truth,
                int ox, int oy, OnePhotoFigures& f) {
    std::vector<size_t> order(f.visemes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return f.visemes[a].psnrDb < f.visemes[b].psnrDb; });
    const int w = truth.mask.width, h = truth.mask.height, gap = 8;
    f.sheet = synth::RgbaImage(3 * w + 2 * gap, 4 * h + 3 * gap);
    for (size_t row = 0; row < 4 && row < order.size(); ++row) {
        const size_t v = order[row];
        synth::RgbaImage a(w, h), b(w, h), d(w, h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const int tx = truth.cropX + x, ty = truth.cropY + y;
                const int mx = std::clamp(tx - ox, 0, made.visemes[v].width - 1);
                const int my = std::clamp(ty - oy, 0, made.visemes[v].height - 1);
                for (int c = 0; c < 3; ++c) {
                    const int mv = made.visemes[v].at(mx, my)[c],
                              dv = drawn.visemes[v].at(tx, ty)[c];
                    a.at(x, y)[c] = static_cast<uint8_t>(mv);
                    b.at(x, y)[c] = static_cast<uint8_t>(dv);
                    d.at(x, y)[c] = static_cast<uint8_t>(std::min(255, 4 * std::abs(mv - dv)));
                }
            }
        }
        const int y0 = static_cast<int>(row) * (h + gap);
        paste(f.sheet, a, 0, y0);
        paste(f.sheet, b, w + gap, y0);
        paste(f.sheet, d, 2 * (w + gap), y0);
        char label[96];
        std::snprintf(label, sizeof label, "%s %.1f dB", f.visemes[v].name.c_str(),
                      f.visemes[v].psnrDb);
        f.sheetRows.push_back(label);
    }
}

// The drawing's own lips at rest as the 20 iBUG mouth points (49-68), where a careful hand
// would mark them.
MarkedPoints drawnLips(const presenter::Posture& rest) {
    MarkedPoints m;
    const double outerUpper[7] = {-1, -2.0 / 3, -1.0 / 3, 0, 1.0 / 3, 2.0 / 3, 1};
    for (size_t i = 0; i < 7; ++i) {
        m[48 + i] = presenter::outerLipPoint(rest, outerUpper[i], true);
    }
    const double outerLower[5] = {2.0 / 3, 1.0 / 3, 0, -1.0 / 3, -2.0 / 3};
    for (size_t i = 0; i < 5; ++i) {
        m[55 + i] = presenter::outerLipPoint(rest, outerLower[i], false);
    }
    m[60] = presenter::innerLipPoint(rest, -0.95, true);
    m[64] = presenter::innerLipPoint(rest, 0.95, true);
    const double inner[3] = {-1.0 / 3, 0, 1.0 / 3};
    for (size_t i = 0; i < 3; ++i) {
        m[61 + i] = presenter::innerLipPoint(rest, inner[i], true);
        m[67 - i] = presenter::innerLipPoint(rest, inner[i], false);
    }
    return m;
}

OnePhotoFigures measureOnePhoto(const std::filesystem::path& posturesFile,
                                const synth::PhoneticTables& tables,
                                const LandmarkDetector& detector,
                                const std::filesystem::path& workDir, bool drawnLipPoints) {
    const std::vector<presenter::Posture> postures = presenter::loadPostures(posturesFile, tables);
    const synth::ImageBase truth = presenter::makePresenter(tables, postures);
    std::filesystem::create_directories(workDir);
    const auto restFace = workDir / "ana-repouso.png";
    synth::writePng(restFace, truth.face);
    BuildOptions options;
    options.name = "Ana (one photo)";
    options.consent = "the built-in presenter, drawn: no person";
    options.source = "its rest face";
    options.maxInterOcular = 1000;  // measured at the drawing's own size
    const auto& rest = postures[static_cast<size_t>(tables.restViseme())];
    if (drawnLipPoints) {
        options.handPoints[restFace.filename().string()] = drawnLips(rest);
    }
    OnePhotoFigures f;
    BuildResult built = buildFromPortrait(restFace, posturesFile, options, detector, tables);
    f.report = built.report;
    if (built.report.failed()) {
        throw core::InputError("the one-photo build of the presenter's rest face failed:\n" +
                               reportText(built.report));
    }
    auto found = detector.detect(truth.face);
    if (found.empty()) {
        throw core::InputError("dlib finds no face on the presenter's rest face");
    }
    if (drawnLipPoints) {
        const MarkedPoints lips = drawnLips(rest);
        for (size_t i = 48; i < 68; ++i) {
            found[0].points[i] = *lips[i];
        }
    }
    const BaseFaces made = facesOf(built.base);
    const BaseFaces drawn = facesOf(truth);
    if (built.report.faceFactor != 1) {  // the comparison below maps pixel to pixel
        throw std::logic_error("one-photo: the rest face was reduced for the build");
    }
    const int ox = built.report.faceX, oy = built.report.faceY;
    for (size_t v = 0; v < postures.size(); ++v) {
        OnePhotoViseme m;
        m.name = tables.visemes()[v].name;
        m.psnrDb = psnrInMask(made.visemes[v], ox, oy, drawn.visemes[v], truth);
        m.contourPx =
            contourDistance(portrait::posed(found[0].points, postures[v], rest), postures[v]);
        f.visemes.push_back(m);
    }
    // the rest viseme is the portrait itself: not a made viseme
    double psnr = 0, contour = 0;
    f.worstPsnrDb = 1e9;
    for (size_t v = 0; v < f.visemes.size(); ++v) {
        const auto& m = f.visemes[v];
        if (v == static_cast<size_t>(tables.restViseme())) {
            f.restContourPx = m.contourPx;
            continue;
        }
        psnr += m.psnrDb, contour += m.contourPx, ++f.made;
        if (m.psnrDb < f.worstPsnrDb) {
            f.worstPsnrDb = m.psnrDb, f.worst = m.name;
        }
    }
    f.meanPsnrDb = f.made > 0 ? psnr / double(f.made) : 0;
    f.meanContourPx = f.made > 0 ? contour / double(f.made) : 0;
    worstSheet(made, drawn, truth, ox, oy, f);
    return f;
}

std::string onePhotoLine(const OnePhotoFigures& f) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "one-photo: visemes=%zu mean_psnr_db=%.1f worst_psnr_db=%.1f worst=%s "
                  "mean_contour_px=%.2f",
                  f.made, f.meanPsnrDb, f.worstPsnrDb, f.worst.c_str(), f.meanContourPx);
    return line;
}

}  // namespace rosto::photo_builder
