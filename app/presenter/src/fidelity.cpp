#include "rosto/presenter/fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cairo_image.hpp"
#include "face_drawing.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::presenter {

namespace {

constexpr double kMaxPsnr = 99;

Posture between(const Posture& a, const Posture& b, double h) {
    const auto mix = [h](double x, double y) { return x + (y - x) * h; };
    return {mix(a.jaw, b.jaw),     mix(a.aperture, b.aperture), mix(a.width, b.width),
            mix(a.round, b.round), mix(a.upper, b.upper),       mix(a.lower, b.lower),
            mix(a.tip, b.tip),     mix(a.tuck, b.tuck)};
}

// The presenter drawn at `posture`, only its mouth-and-chin crop.
synth::RgbaImage drawnCrop(const Posture& posture, const synth::ImageBase& base,
                           const PresenterSize& size) {
    const Surface surface = makeSurface(base.cropWidth(), base.cropHeight());
    {
        const Context cr = makeContext(surface.get());
        cairo_translate(cr.get(), -base.cropX, -base.cropY);
        cairo_scale(cr.get(), size.faceWidth() / kDesignWidth, size.faceHeight() / kDesignHeight);
        drawFace(cr.get(), posture, false);
    }
    return toImage(surface.get());
}

// The renderer's frame at ease position s of from → to, its crop only.
synth::RgbaImage renderedCrop(synth::Renderer& renderer, const synth::ImageBase& base,
                              synth::VisemeId from, synth::VisemeId to, double s,
                              synth::RgbaImage& frame) {
    const synth::Pose pose = synth::poseBetween(base, from, to, s);
    renderer.renderFrame(pose, frame);
    return synth::cropOf(frame, base.cropX, base.cropY, base.cropWidth(), base.cropHeight());
}

double psnr(const synth::RgbaImage& a, const synth::RgbaImage& b, const synth::GreyImage& mask) {
    double sum = 0;
    long n = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            if (mask.at(x, y) == 0) {
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const double d = a.at(x, y)[c] - b.at(x, y)[c];
                sum += d * d;
            }
            n += 3;
        }
    }
    if (n == 0 || sum == 0) {
        return kMaxPsnr;
    }
    return std::min(kMaxPsnr, 10 * std::log10(255.0 * 255.0 / (sum / static_cast<double>(n))));
}

}  // namespace

FidelityReport measureFidelity(const synth::PhoneticTables& tables,
                               const std::vector<Posture>& postures, const synth::ImageBase& base,
                               const PresenterSize& size, const std::vector<double>& positions,
                               size_t keepWorst, const std::vector<VisemePair>& pairs) {
    synth::Renderer renderer(base);
    synth::RgbaImage frame;
    FidelityReport report;
    report.positions = positions;
    std::vector<FidelitySample> worstPerPair;
    double sum = 0;
    long count = 0;
    std::vector<VisemePair> measured = pairs;
    if (measured.empty()) {
        const auto n = static_cast<synth::VisemeId>(tables.visemes().size());
        for (synth::VisemeId a = 0; a < n; ++a) {
            for (synth::VisemeId b = 0; b < n; ++b) {
                if (a != b) {
                    measured.emplace_back(a, b);
                }
            }
        }
    }
    for (const auto& [a, b] : measured) {
        ++report.pairs;
        FidelitySample worst{a, b, 0, kMaxPsnr + 1};
        for (const double s : positions) {
            const double db =
                psnr(renderedCrop(renderer, base, a, b, s, frame),
                     drawnCrop(between(postures[static_cast<size_t>(a)],
                                       postures[static_cast<size_t>(b)], synth::hermiteEase(s)),
                               base, size),
                     base.mask);
            sum += db;
            ++count;
            if (db < worst.psnrDb) {
                worst = {a, b, s, db};
            }
        }
        worstPerPair.push_back(worst);
    }
    report.meanPsnrDb = count > 0 ? sum / static_cast<double>(count) : 0;
    std::sort(worstPerPair.begin(), worstPerPair.end(),
              [](const FidelitySample& x, const FidelitySample& y) { return x.psnrDb < y.psnrDb; });
    worstPerPair.resize(std::min(keepWorst, worstPerPair.size()));
    report.worst = std::move(worstPerPair);
    return report;
}

std::string fidelityLine(const FidelityReport& report, const synth::PhoneticTables& tables) {
    std::string positions;
    for (const double s : report.positions) {
        char text[16];
        std::snprintf(text, sizeof text, "%g", s);
        positions += (positions.empty() ? "" : ",") + std::string(text);
    }
    char line[256];
    const FidelitySample worst = report.worst.empty() ? FidelitySample{} : report.worst.front();
    std::snprintf(line, sizeof line,
                  "fidelity: pairs=%d s=%s mean_psnr_db=%.2f worst_psnr_db=%.2f worst_pair=%s>%s",
                  report.pairs, positions.c_str(), report.meanPsnrDb, worst.psnrDb,
                  tables.visemes()[static_cast<size_t>(worst.from)].name.c_str(),
                  tables.visemes()[static_cast<size_t>(worst.to)].name.c_str());
    return line;
}

void writeFidelitySheet(const FidelityReport& report, const synth::PhoneticTables& tables,
                        const std::vector<Posture>& postures, const synth::ImageBase& base,
                        const PresenterSize& size, const std::filesystem::path& file) {
    synth::Renderer renderer(base);
    synth::RgbaImage frame;
    const int w = base.cropWidth();
    const int h = base.cropHeight();
    const int gap = 10;
    const int labelH = 28;
    const int rows = static_cast<int>(report.worst.size());
    const Surface sheet = makeSurface(3 * w + 4 * gap, rows * (h + labelH + gap) + gap + 30);
    const Context cr = makeContext(sheet.get());
    startSheet(cr.get());
    cairo_set_font_size(cr.get(), 15);
    cairo_move_to(cr.get(), gap, 20);
    cairo_show_text(cr.get(), "rendered  |  true in-between  |  difference ×4");
    for (int r = 0; r < rows; ++r) {
        const FidelitySample& f = report.worst[static_cast<size_t>(r)];
        const synth::RgbaImage rendered = renderedCrop(renderer, base, f.from, f.to, f.s, frame);
        const synth::RgbaImage truth =
            drawnCrop(between(postures[static_cast<size_t>(f.from)],
                              postures[static_cast<size_t>(f.to)], synth::hermiteEase(f.s)),
                      base, size);
        synth::RgbaImage difference(w, h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                for (int c = 0; c < 3; ++c) {
                    difference.at(x, y)[c] = static_cast<uint8_t>(
                        std::min(255, 4 * std::abs(rendered.at(x, y)[c] - truth.at(x, y)[c])));
                }
                difference.at(x, y)[3] = 255;
            }
        }
        const double top = 30 + r * (h + labelH + gap);
        char label[128];
        std::snprintf(label, sizeof label, "<%s> → <%s>, s = %.2f: %.1f dB",
                      tables.visemes()[static_cast<size_t>(f.from)].name.c_str(),
                      tables.visemes()[static_cast<size_t>(f.to)].name.c_str(), f.s, f.psnrDb);
        cairo_set_source_rgb(cr.get(), 0.1, 0.1, 0.1);
        cairo_move_to(cr.get(), gap, top + 18);
        cairo_show_text(cr.get(), label);
        int column = 0;
        for (const synth::RgbaImage* image :
             std::initializer_list<const synth::RgbaImage*>{&rendered, &truth, &difference}) {
            const Surface cell = toSurface(*image, 0, 0, w, h);
            cairo_set_source_surface(cr.get(), cell.get(), gap + column * (w + gap), top + labelH);
            cairo_paint(cr.get());
            ++column;
        }
    }
    synth::writePng(file, toImage(sheet.get()));
}

}  // namespace rosto::presenter
