#include "rosto/photo_builder/registration.hpp"

#include <algorithm>
#include <cmath>

namespace rosto::photo_builder {

namespace {

std::vector<synth::Point2> pick(const Landmarks& points) {
    std::vector<synth::Point2> out;
    for (const int i : referencePointIndices()) {
        out.push_back(points[static_cast<size_t>(i)]);
    }
    return out;
}

// λ in base-face pixels, for a face whose eyes are `interOcular` apart. About ten eye distances
// leaves the warp close to the least-squares affine map of the points: at this many points,
// spread over eyes and nose only, anything bendier follows the detector's noise, not the face.
double smoothingFor(double interOcular) {
    return 10 * interOcular;
}

}  // namespace

const std::vector<int>& referencePointIndices() {
    static const std::vector<int> indices = {36, 39, 42, 45, 27, 28, 29, 30, 31, 33, 35};
    return indices;
}

std::optional<Registration> registerOnto(const Landmarks& base, const Landmarks& photo) {
    const auto from = pick(base);
    const auto to = pick(photo);
    const double iod = std::hypot(base[45].x - base[36].x, base[45].y - base[36].y);
    const double lambda = smoothingFor(iod);
    auto toPhoto = synth::RbfWarp::fit(from, to, lambda);
    auto toBase = synth::RbfWarp::fit(to, from, lambda);
    if (!toPhoto || !toBase || !(iod > 0)) {
        return std::nullopt;
    }
    Registration r{std::move(*toPhoto), std::move(*toBase), 0, 0};
    for (size_t i = 0; i < from.size(); ++i) {
        const synth::Point2 q = r.toBase(to[i]);
        const double e = std::hypot(q.x - from[i].x, q.y - from[i].y);
        r.residualMeanPx += e / static_cast<double>(from.size());
        r.residualMaxPx = std::max(r.residualMaxPx, e);
    }
    return r;
}

}  // namespace rosto::photo_builder
