#pragma once

// The RBF spatial transform of docs/system.md: affine part plus multiquadric radial terms with a
// per-anchor radius, fitted so that every anchor P_i maps exactly onto Q_i.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/simd.hpp"

namespace rosto::synth {

// Warps that share their anchors `from` and differ in their targets: one system matrix, one
// elimination, and one kernel evaluation per point and centre serve all of them. The renderer's
// two backward maps of a frame (onto its two key images) are such a set.
class RbfWarpSet {
  public:
    // Fits every target from n >= 3 anchor pairs by solving the (n+3)x(n+3) system. Returns
    // nullopt when the anchors are degenerate (duplicates, all on one line), where the system is
    // singular, or when a target's size differs from `from`'s.
    //
    // With `smoothing` λ > 0 (pixels) it is added to the diagonal of the radial block: the warp
    // no longer passes exactly through noisy points (detected landmarks) but bends less; as λ
    // grows it tends to the least-squares affine map. 0 interpolates exactly (the morph).
    //
    // `simd` (which must be supported) vectorises the elimination; every path gives the same
    // coefficients, bit for bit.
    static std::optional<RbfWarpSet> fit(const std::vector<Point2>& from,
                                         const std::vector<const std::vector<Point2>*>& targets,
                                         double smoothing = 0, Simd simd = bestSimd());

    size_t size() const { return coefficients_.size(); }

    // Warp k at p.
    Point2 at(size_t k, Point2 p) const;

    // Every warp at the points (x0 + i·step, y), i < count: warp k's coordinates go to xs[k][i],
    // ys[k][i]. The same values as at(), point by point (same operations in the same order),
    // vectorised across the points with `simd` (which must be supported).
    //
    // `kept`, when given, holds for each centre j either null or centre j's kernel values at
    // these points as kernelRow gave them for a set whose centre j and radius were the same
    // (a caller that evaluates the same points frame after frame keeps those of the centres that
    // do not move): they are used instead of computing them again, with the same result.
    void evaluateRow(double x0, double step, double y, int count, double* const* xs,
                     double* const* ys, Simd simd = bestSimd(),
                     const double* const* kept = nullptr) const;

    // Centre j's kernel values at the points (x0 + i·step, y), i < count, into phi: what
    // evaluateRow computes for it, bit for bit.
    void kernelRow(size_t j, double x0, double step, double y, int count, double* phi,
                   Simd simd = bestSimd()) const;

    size_t centreCount() const { return centres_.size(); }
    Point2 centre(size_t j) const { return centres_.at(j); }
    // Centre j's multiquadric radius squared: its squared distance to the nearest other centre.
    double radiusSquared(size_t j) const { return radiusSquared_.at(j); }

  private:
    struct Coefficients {
        std::vector<double> alpha, beta;  // radial weights for u and v
        double a[3] = {0, 0, 0};          // u = a1 + a2 x + a3 y + ...
        double b[3] = {0, 0, 0};
    };
    std::vector<Point2> centres_;
    std::vector<double> radiusSquared_;
    std::vector<Coefficients> coefficients_;
};

// Two anchors that may meet (the inner edges of the lips where they close): kept at least
// `minGap` apart vertically about their midpoint, each at its own x, since two anchors at one
// place make the warp singular. Apart already, they are returned as they are.
std::pair<Point2, Point2> keptApart(Point2 upper, Point2 lower, double minGap);

// One warp: a set of one.
class RbfWarp {
  public:
    static std::optional<RbfWarp> fit(const std::vector<Point2>& from,
                                      const std::vector<Point2>& to, double smoothing = 0);

    Point2 operator()(Point2 p) const { return set_.at(0, p); }

  private:
    explicit RbfWarp(RbfWarpSet set) : set_(std::move(set)) {}
    RbfWarpSet set_;
};

}  // namespace rosto::synth
