#include "rosto/synth/rbf_warp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rosto/synth/simd.hpp"

namespace rosto::synth {

namespace {

// Squared, as the kernel uses it: std::hypot's care for overflow took 8 % of a 60-anchor frame,
// and anchors are pixel coordinates.
double squaredDistance(Point2 a, Point2 b) {
    const double dx = a.x - b.x;
    const double dy = a.y - b.y;
    return dx * dx + dy * dy;
}

// Solves M X = R for the columns of R by Gaussian elimination with partial pivoting, in place.
// M is n×n and R n×k, both row-major. Partial pivoting keeps the multiquadric system (symmetric,
// indefinite because of the side conditions) stable at the 30-60 anchors a base may carry.
// Instantiated once per instruction set below: the row updates vectorise element by element (no
// fused multiply-add), so every path gives the same bits.
[[gnu::always_inline]] inline bool solveBody(double* __restrict m, double* __restrict r, size_t n,
                                             size_t k) {
    double scale = 0;
    for (size_t i = 0; i < n * n; ++i) {
        scale = std::max(scale, std::abs(m[i]));
    }
    const double tiny = scale * 1e-12;
    for (size_t col = 0; col < n; ++col) {
        size_t pivot = col;
        for (size_t row = col + 1; row < n; ++row) {
            if (std::abs(m[row * n + col]) > std::abs(m[pivot * n + col])) {
                pivot = row;
            }
        }
        if (std::abs(m[pivot * n + col]) <= tiny) {
            return false;
        }
        if (pivot != col) {
            std::swap_ranges(m + pivot * n, m + pivot * n + n, m + col * n);
            std::swap_ranges(r + pivot * k, r + pivot * k + k, r + col * k);
        }
        const double* pivotRow = m + col * n;
        for (size_t row = col + 1; row < n; ++row) {
            double* target = m + row * n;
            const double f = target[col] / pivotRow[col];
            if (f == 0) {
                continue;
            }
            for (size_t c = col; c < n; ++c) {
                target[c] -= f * pivotRow[c];
            }
            for (size_t c = 0; c < k; ++c) {
                r[row * k + c] -= f * r[col * k + c];
            }
        }
    }
    for (size_t i = n; i-- > 0;) {
        for (size_t c = 0; c < k; ++c) {
            double sum = r[i * k + c];
            for (size_t j = i + 1; j < n; ++j) {
                sum -= m[i * n + j] * r[j * k + c];
            }
            r[i * k + c] = sum / m[i * n + i];
        }
    }
    return true;
}

bool solvePortable(double* m, double* r, size_t n, size_t k) {
    return solveBody(m, r, n, k);
}

#if defined(ROSTO_X86_SIMD)
// The elimination is 8.6 % of a 60-anchor frame on the SSE2 path (perf).
[[gnu::target("avx2")]] bool solveAvx2(double* m, double* r, size_t n, size_t k) {
    return solveBody(m, r, n, k);
}
#endif

bool solve(std::vector<double>& m, std::vector<double>& r, size_t n, size_t k, Simd simd) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        return solveAvx2(m.data(), r.data(), n, k);
    }
#endif
    (void)simd;
    return solvePortable(m.data(), r.data(), n, k);
}

struct RowJob {
    const std::vector<Point2>& centres;
    const std::vector<double>& radiusSquared;
    double x0, step, y;
    int count;
    const double* const* kept;  // per centre, its kernel values kept by the caller, or null
};

// Centre j's kernel values along the row: the one place they are computed, so that values a
// caller kept are the same bits as values computed again.
[[gnu::always_inline]] inline void kernelValues(const RowJob& job, size_t j,
                                                double* __restrict phi) {
    const double cx = job.centres[j].x;
    const double dy = job.y - job.centres[j].y;
    const double dyy = dy * dy;
    const double r2 = job.radiusSquared[j];
    for (int i = 0; i < job.count; ++i) {
        const double dx = (job.x0 + i * job.step) - cx;
        phi[i] = std::sqrt(dx * dx + dyy + r2);
    }
}

// The body of evaluateRow, written so that the compiler vectorises the loops over the points
// (each point's sum keeps at()'s order, so vectorising does not change a bit) and instantiated
// once per instruction set below.
template <typename Coefficients>
[[gnu::always_inline]] inline void evaluateRowBody(const RowJob& job,
                                                   const std::vector<Coefficients>& warps,
                                                   double* const* xs, double* const* ys,
                                                   double* phi) {
    const int count = job.count;
    for (size_t k = 0; k < warps.size(); ++k) {
        const auto& w = warps[k];
        double* __restrict u = xs[k];
        double* __restrict v = ys[k];
        for (int i = 0; i < count; ++i) {
            const double px = job.x0 + i * job.step;
            u[i] = w.a[0] + w.a[1] * px + w.a[2] * job.y;
            v[i] = w.b[0] + w.b[1] * px + w.b[2] * job.y;
        }
    }
    // Four centres at a time, each point's sum still in the centres' order: a point's u and v
    // are read and written once per four centres instead of once per centre.
    constexpr size_t kBlock = 4;
    const size_t n = job.centres.size();
    for (size_t j0 = 0; j0 < n; j0 += kBlock) {
        const size_t m = std::min(kBlock, n - j0);
        const double* values[kBlock];
        for (size_t b = 0; b < kBlock; ++b) {
            if (b >= m) {
                values[b] = nullptr;
                continue;
            }
            values[b] = job.kept != nullptr ? job.kept[j0 + b] : nullptr;
            if (values[b] == nullptr) {
                double* row = phi + b * static_cast<size_t>(count);
                kernelValues(job, j0 + b, row);
                values[b] = row;
            }
        }
        for (size_t k = 0; k < warps.size(); ++k) {
            const auto& w = warps[k];
            double* __restrict u = xs[k];
            double* __restrict v = ys[k];
            if (m == kBlock) {
                const double a0 = w.alpha[j0], a1 = w.alpha[j0 + 1], a2 = w.alpha[j0 + 2],
                             a3 = w.alpha[j0 + 3];
                const double b0 = w.beta[j0], b1 = w.beta[j0 + 1], b2 = w.beta[j0 + 2],
                             b3 = w.beta[j0 + 3];
                const double* __restrict p0 = values[0];
                const double* __restrict p1 = values[1];
                const double* __restrict p2 = values[2];
                const double* __restrict p3 = values[3];
                for (int i = 0; i < count; ++i) {
                    double x = u[i];
                    double y = v[i];
                    x += a0 * p0[i];
                    y += b0 * p0[i];
                    x += a1 * p1[i];
                    y += b1 * p1[i];
                    x += a2 * p2[i];
                    y += b2 * p2[i];
                    x += a3 * p3[i];
                    y += b3 * p3[i];
                    u[i] = x;
                    v[i] = y;
                }
                continue;
            }
            for (size_t b = 0; b < m; ++b) {
                const double alpha = w.alpha[j0 + b];
                const double beta = w.beta[j0 + b];
                const double* __restrict p = values[b];
                for (int i = 0; i < count; ++i) {
                    u[i] += alpha * p[i];
                    v[i] += beta * p[i];
                }
            }
        }
    }
}

}  // namespace

std::pair<Point2, Point2> keptApart(Point2 upper, Point2 lower, double minGap) {
    const double gap = std::max(minGap, lower.y - upper.y);
    const double middle = (upper.y + lower.y) / 2;
    return {{upper.x, middle - gap / 2}, {lower.x, middle + gap / 2}};
}

std::optional<RbfWarpSet> RbfWarpSet::fit(const std::vector<Point2>& from,
                                          const std::vector<const std::vector<Point2>*>& targets,
                                          double smoothing, Simd simd) {
    const size_t n = from.size();
    if (n < 3 || targets.empty() || !(smoothing >= 0) || !std::isfinite(smoothing)) {
        return std::nullopt;
    }
    for (const auto* to : targets) {
        if (to == nullptr || to->size() != n) {
            return std::nullopt;
        }
    }
    RbfWarpSet set;
    set.centres_ = from;
    set.radiusSquared_.resize(n);
    for (size_t j = 0; j < n; ++j) {
        double r2 = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < n; ++i) {
            if (i != j) {
                r2 = std::min(r2, squaredDistance(from[i], from[j]));
            }
        }
        if (!(r2 > 0) || !std::isfinite(r2)) {
            return std::nullopt;  // two anchors at the same place, or not numbers
        }
        set.radiusSquared_[j] = r2;
    }
    // Unknowns: alpha_1..n, a1, a2, a3. Rows 0..n-1: interpolation; rows n..n+2: side
    // conditions. Right-hand sides: u then v of every target.
    const size_t size = n + 3;
    const size_t k = targets.size() * 2;
    std::vector<double> m(size * size, 0);
    std::vector<double> r(size * k, 0);
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) {
            m[i * size + j] = std::sqrt(squaredDistance(from[i], from[j]) + set.radiusSquared_[j]);
        }
        m[i * size + i] += smoothing;
        m[i * size + n] = 1;
        m[i * size + n + 1] = from[i].x;
        m[i * size + n + 2] = from[i].y;
        m[n * size + i] = 1;
        m[(n + 1) * size + i] = from[i].x;
        m[(n + 2) * size + i] = from[i].y;
        for (size_t t = 0; t < targets.size(); ++t) {
            r[i * k + 2 * t] = (*targets[t])[i].x;
            r[i * k + 2 * t + 1] = (*targets[t])[i].y;
        }
    }
    if (!solve(m, r, size, k, simd)) {
        return std::nullopt;
    }
    set.coefficients_.resize(targets.size());
    for (size_t t = 0; t < targets.size(); ++t) {
        Coefficients& c = set.coefficients_[t];
        c.alpha.resize(n);
        c.beta.resize(n);
        for (size_t i = 0; i < n; ++i) {
            c.alpha[i] = r[i * k + 2 * t];
            c.beta[i] = r[i * k + 2 * t + 1];
        }
        for (size_t a = 0; a < 3; ++a) {
            c.a[a] = r[(n + a) * k + 2 * t];
            c.b[a] = r[(n + a) * k + 2 * t + 1];
        }
        for (const double x : c.alpha) {
            if (!std::isfinite(x)) {
                return std::nullopt;
            }
        }
    }
    return set;
}

Point2 RbfWarpSet::at(size_t k, Point2 p) const {
    const Coefficients& w = coefficients_.at(k);
    double x = w.a[0] + w.a[1] * p.x + w.a[2] * p.y;
    double y = w.b[0] + w.b[1] * p.x + w.b[2] * p.y;
    for (size_t j = 0; j < centres_.size(); ++j) {
        const double dx = p.x - centres_[j].x;
        const double dy = p.y - centres_[j].y;
        const double dyy = dy * dy;  // as evaluateRow rounds it
        const double phi = std::sqrt(dx * dx + dyy + radiusSquared_[j]);
        x += w.alpha[j] * phi;
        y += w.beta[j] * phi;
    }
    return {x, y};
}

namespace {

void evaluateRowPortable(const RowJob& job, const auto& warps, double* const* xs, double* const* ys,
                         double* phi) {
    evaluateRowBody(job, warps, xs, ys, phi);
}

void kernelValuesPortable(const RowJob& job, size_t j, double* phi) {
    kernelValues(job, j, phi);
}

#if defined(ROSTO_X86_SIMD)
[[gnu::target("avx2")]] void evaluateRowAvx2(const RowJob& job, const auto& warps,
                                             double* const* xs, double* const* ys, double* phi) {
    evaluateRowBody(job, warps, xs, ys, phi);
}

[[gnu::target("avx2")]] void kernelValuesAvx2(const RowJob& job, size_t j, double* phi) {
    kernelValues(job, j, phi);
}
#endif

}  // namespace

void RbfWarpSet::kernelRow(size_t j, double x0, double step, double y, int count, double* phi,
                           Simd simd) const {
    if (count <= 0 || j >= centres_.size()) {
        return;
    }
    const RowJob job{centres_, radiusSquared_, x0, step, y, count, nullptr};
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        kernelValuesAvx2(job, j, phi);
        return;
    }
#endif
    (void)simd;
    kernelValuesPortable(job, j, phi);
}

void RbfWarpSet::evaluateRow(double x0, double step, double y, int count, double* const* xs,
                             double* const* ys, Simd simd, const double* const* kept) const {
    if (count <= 0) {
        return;
    }
    // Scratch for one row's kernel values; the renderer's rows are a few dozen nodes.
    thread_local std::vector<double> phi;
    phi.resize(static_cast<size_t>(count) * 4);  // four rows: evaluateRowBody's block
    const RowJob job{centres_, radiusSquared_, x0, step, y, count, kept};
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        evaluateRowAvx2(job, coefficients_, xs, ys, phi.data());
        return;
    }
#endif
    (void)simd;
    evaluateRowPortable(job, coefficients_, xs, ys, phi.data());
}

std::optional<RbfWarp> RbfWarp::fit(const std::vector<Point2>& from, const std::vector<Point2>& to,
                                    double smoothing) {
    auto set = RbfWarpSet::fit(from, {&to}, smoothing);
    if (!set) {
        return std::nullopt;
    }
    return RbfWarp(std::move(*set));
}

}  // namespace rosto::synth
