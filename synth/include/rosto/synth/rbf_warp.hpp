#pragma once

// The RBF spatial transform of docs/system.md: affine part plus multiquadric radial terms with a
// per-anchor radius, fitted so that every anchor P_i maps exactly onto Q_i.

#include <optional>
#include <vector>

#include "rosto/synth/image.hpp"

namespace rosto::synth {

class RbfWarp {
  public:
    // Fits u(P), v(P) from n >= 3 anchor pairs by solving the (n+3)x(n+3) system (same matrix
    // for both coordinates). Returns nullopt when the anchors are degenerate (duplicates, all on
    // one line), where the system is singular.
    //
    // With `smoothing` λ > 0 (pixels) it is added to the diagonal of the radial block: the warp
    // no longer passes exactly through noisy points (detected landmarks) but bends less; as λ
    // grows it tends to the least-squares affine map. 0 interpolates exactly (the morph).
    static std::optional<RbfWarp> fit(const std::vector<Point2>& from,
                                      const std::vector<Point2>& to, double smoothing = 0);

    Point2 operator()(Point2 p) const;

  private:
    std::vector<Point2> centres_;
    std::vector<double> radiusSquared_;
    std::vector<double> alpha_, beta_;  // radial weights for u and v
    double a_[3] = {0, 0, 0};           // u = a1 + a2 x + a3 y + ...
    double b_[3] = {0, 0, 0};
};

}  // namespace rosto::synth
