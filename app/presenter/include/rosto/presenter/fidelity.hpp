#pragma once

// How faithful the renderer's in-between frames are. The built-in presenter can draw any
// posture, so it can draw the true in-between of a transition: the posture half-way (on the same
// ease) between two visemes' postures. The renderer's frame at that instant, made from the two
// key images, is compared with it over the mouth-and-chin region (inside the mask's outer
// contour), as PSNR.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rosto/presenter/presenter.hpp"

namespace rosto::presenter {

struct FidelitySample {
    synth::VisemeId from = 0, to = 0;
    double s = 0;  // ease position in the transition, 0..1 (before the ease is applied)
    double psnrDb = 0;
};

struct FidelityReport {
    int pairs = 0;
    std::vector<double> positions;
    double meanPsnrDb = 0;              // over every pair and position
    std::vector<FidelitySample> worst;  // the worst pairs, each at its worst position, worst first
};

using VisemePair = std::pair<synth::VisemeId, synth::VisemeId>;

// `base` is makePresenter(tables, postures, size): the key images the renderer morphs.
// `pairs` (empty: every ordered pair of different visemes) at each of `positions` (e.g. 0.25,
// 0.5, 0.75); keeps the `keepWorst` worst pairs. PSNR is capped at 99 dB (identical pixels).
FidelityReport measureFidelity(const synth::PhoneticTables& tables,
                               const std::vector<Posture>& postures, const synth::ImageBase& base,
                               const PresenterSize& size, const std::vector<double>& positions,
                               size_t keepWorst = 8, const std::vector<VisemePair>& pairs = {});

// "fidelity: pairs=1122 s=0.25,0.5,0.75 mean_psnr_db=… worst_psnr_db=… worst_pair=a>p1"
std::string fidelityLine(const FidelityReport& report, const synth::PhoneticTables& tables);

// The worst pairs, a row each: the renderer's frame, the true in-between, their difference
// (×4), labelled; a PNG, written atomically.
void writeFidelitySheet(const FidelityReport& report, const synth::PhoneticTables& tables,
                        const std::vector<Posture>& postures, const synth::ImageBase& base,
                        const PresenterSize& size, const std::filesystem::path& file);

}  // namespace rosto::presenter
