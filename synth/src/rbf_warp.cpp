#include "rosto/synth/rbf_warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "rosto/synth/simd.hpp"

namespace rosto::synth {

namespace {

// The multiquadric kernel at offset (dx, dy) from a centre of radius² r2, given dy²: the one
// formula at() and the row evaluation share, so that both give the same bits.
inline double multiquadric(double dx, double dyy, double r2) {
    return std::sqrt(dx * dx + dyy + r2);
}

// The system [M | R] of a fit, built and solved in one block of rows `stride` doubles apart:
// M is n×n (the kernel block, the side conditions), R the right-hand sides from column n on.
// R is padded with zero columns to a multiple of four, the stride is a multiple of four and the
// block 32-byte aligned, so that rows and their updates start on whole vectors (see solveBody).
struct System {
    size_t n = 0, k = 0, stride = 0;
    double* a = nullptr;
    double* factors = nullptr;  // n doubles of scratch for the elimination
    double& at(size_t row, size_t col) { return a[row * stride + col]; }
};

// Per thread, reused: a 63-unknown system is 32 KB, built every frame.
System systemScratch(size_t n, size_t k) {
    thread_local std::vector<double> storage;
    System s;
    s.n = n;
    s.k = (k + 3) / 4 * 4;
    s.stride = (n + s.k + 3) / 4 * 4;
    storage.assign(n * s.stride + n + 4, 0.0);
    auto address = reinterpret_cast<std::uintptr_t>(storage.data());
    s.a = storage.data() + ((32 - address % 32) % 32) / sizeof(double);
    s.factors = s.a + n * s.stride;
    return s;
}

// The radial block of the fit's system from anchors xs, ys (m of them): each centre's radius
// squared (its squared distance to the nearest other one) into r2, then
// sqrt(|p_i − p_j|² + r2_j) at (i, j). False when two anchors coincide or are not numbers.
// Instantiated per instruction set below: the loops vectorise element by element, and the
// square root is exact, so every path gives the same bits.
[[gnu::always_inline]] inline bool radialBlockBody(const double* __restrict xs,
                                                   const double* __restrict ys, size_t m,
                                                   double* __restrict r2, double* __restrict a,
                                                   size_t stride) {
    for (size_t j = 0; j < m; ++j) {
        r2[j] = std::numeric_limits<double>::infinity();
    }
    for (size_t i = 0; i < m; ++i) {
        double* __restrict row = a + i * stride;
        const double xi = xs[i];
        const double yi = ys[i];
        for (size_t j = 0; j < m; ++j) {
            const double dx = xi - xs[j];
            const double dy = yi - ys[j];
            row[j] = dx * dx + dy * dy;
        }
        row[i] = std::numeric_limits<double>::infinity();  // a centre is not its own neighbour
        for (size_t j = 0; j < m; ++j) {
            r2[j] = std::min(row[j], r2[j]);
        }
    }
    for (size_t j = 0; j < m; ++j) {
        if (!(r2[j] > 0) || !std::isfinite(r2[j])) {
            return false;
        }
    }
    for (size_t i = 0; i < m; ++i) {
        double* __restrict row = a + i * stride;
        row[i] = 0;
        for (size_t j = 0; j < m; ++j) {
            row[j] = std::sqrt(row[j] + r2[j]);
        }
    }
    return true;
}

// Solves the system by Gaussian elimination with partial pivoting, in place: R's columns become
// the unknowns. Partial pivoting keeps the multiquadric system (not symmetric: each column has
// its centre's radius; indefinite because of the side conditions) stable at the 30-60 anchors a
// base may carry. Instantiated once per instruction set below: the row updates vectorise element
// by element (no fused multiply-add), so every path gives the same bits.
[[gnu::always_inline]] inline bool solveBody(double* __restrict a, size_t n, size_t k,
                                             size_t stride, double* __restrict factors) {
    // The largest magnitude, kept per column in four lanes so that the loop vectorises: the
    // maximum does not depend on the order it is taken in.
    double lanes[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
        const double* row = a + i * stride;
        size_t j = 0;
        for (; j + 4 <= n; j += 4) {
            for (size_t q = 0; q < 4; ++q) {
                lanes[q] = std::max(lanes[q], std::abs(row[j + q]));
            }
        }
        for (; j < n; ++j) {
            lanes[0] = std::max(lanes[0], std::abs(row[j]));
        }
    }
    const double scale = std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
    const double tiny = scale * 1e-12;
    for (size_t col = 0; col < n; ++col) {
        size_t pivot = col;
        for (size_t row = col + 1; row < n; ++row) {
            if (std::abs(a[row * stride + col]) > std::abs(a[pivot * stride + col])) {
                pivot = row;
            }
        }
        if (std::abs(a[pivot * stride + col]) <= tiny) {
            return false;
        }
        if (pivot != col) {
            std::swap_ranges(a + pivot * stride, a + pivot * stride + stride, a + col * stride);
        }
        const double* pivotRow = a + col * stride;
        // From the vector holding column col: the columns left of it are eliminated and never
        // read again, so updating them too changes no result and spares a partial first vector.
        const size_t first = col / 4 * 4;
        // The rows' factors first, so that their divisions vectorise instead of each row
        // waiting for its own.
        for (size_t row = col + 1; row < n; ++row) {
            factors[row] = a[row * stride + col];
        }
        const double pivotValue = pivotRow[col];
        for (size_t row = col + 1; row < n; ++row) {
            factors[row] /= pivotValue;
        }
        for (size_t row = col + 1; row < n; ++row) {
            double* target = a + row * stride;
            const double f = factors[row];
            if (f == 0) {
                continue;
            }
            for (size_t c = first; c < stride; ++c) {
                target[c] -= f * pivotRow[c];
            }
        }
    }
    // Back substitution, four right-hand sides at once in a register (k is a multiple of
    // four), each still summed in j's order.
    for (size_t i = n; i-- > 0;) {
        for (size_t c0 = n; c0 < n + k; c0 += 4) {
            double* __restrict x = a + i * stride + c0;
            double sum[4] = {x[0], x[1], x[2], x[3]};
            for (size_t j = i + 1; j < n; ++j) {
                const double m = a[i * stride + j];
                const double* __restrict known = a + j * stride + c0;
                for (size_t q = 0; q < 4; ++q) {
                    sum[q] -= m * known[q];
                }
            }
            for (size_t q = 0; q < 4; ++q) {
                x[q] = sum[q] / a[i * stride + i];
            }
        }
    }
    return true;
}

bool radialBlockPortable(const double* xs, const double* ys, size_t m, double* r2, double* a,
                         size_t stride) {
    return radialBlockBody(xs, ys, m, r2, a, stride);
}

bool solvePortable(double* a, size_t n, size_t k, size_t stride, double* factors) {
    return solveBody(a, n, k, stride, factors);
}

#if defined(ROSTO_X86_SIMD)
// The elimination and the radial block's square roots, vectorised with AVX2 where it is there.
[[gnu::target("avx2")]] bool radialBlockAvx2(const double* xs, const double* ys, size_t m,
                                             double* r2, double* a, size_t stride) {
    return radialBlockBody(xs, ys, m, r2, a, stride);
}

[[gnu::target("avx2")]] bool solveAvx2(double* a, size_t n, size_t k, size_t stride,
                                       double* factors) {
    return solveBody(a, n, k, stride, factors);
}
#endif

bool radialBlock(const double* xs, const double* ys, size_t m, double* r2, System& s, Simd simd) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        return radialBlockAvx2(xs, ys, m, r2, s.a, s.stride);
    }
#endif
    (void)simd;
    return radialBlockPortable(xs, ys, m, r2, s.a, s.stride);
}

bool solve(System& s, Simd simd) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        return solveAvx2(s.a, s.n, s.k, s.stride, s.factors);
    }
#endif
    (void)simd;
    return solvePortable(s.a, s.n, s.k, s.stride, s.factors);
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
        phi[i] = multiquadric(dx, dyy, r2);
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
    // Unknowns: alpha_1..n, a1, a2, a3. Rows 0..n-1: interpolation; rows n..n+2: side
    // conditions. Right-hand sides: u then v of every target.
    const size_t size = n + 3;
    const size_t k = targets.size() * 2;
    System system = systemScratch(size, k);
    std::vector<double> xs(n), ys(n);
    for (size_t i = 0; i < n; ++i) {
        xs[i] = from[i].x;
        ys[i] = from[i].y;
    }
    if (!radialBlock(xs.data(), ys.data(), n, set.radiusSquared_.data(), system, simd)) {
        return std::nullopt;  // two anchors at the same place, or not numbers
    }
    for (size_t i = 0; i < n; ++i) {
        system.at(i, i) += smoothing;
        system.at(i, n) = 1;
        system.at(i, n + 1) = from[i].x;
        system.at(i, n + 2) = from[i].y;
        system.at(n, i) = 1;
        system.at(n + 1, i) = from[i].x;
        system.at(n + 2, i) = from[i].y;
        for (size_t t = 0; t < targets.size(); ++t) {
            system.at(i, size + 2 * t) = (*targets[t])[i].x;
            system.at(i, size + 2 * t + 1) = (*targets[t])[i].y;
        }
    }
    if (!solve(system, simd)) {
        return std::nullopt;
    }
    set.coefficients_.resize(targets.size());
    for (size_t t = 0; t < targets.size(); ++t) {
        Coefficients& c = set.coefficients_[t];
        c.alpha.resize(n);
        c.beta.resize(n);
        for (size_t i = 0; i < n; ++i) {
            c.alpha[i] = system.at(i, size + 2 * t);
            c.beta[i] = system.at(i, size + 2 * t + 1);
        }
        for (size_t a = 0; a < 3; ++a) {
            c.a[a] = system.at(n + a, size + 2 * t);
            c.b[a] = system.at(n + a, size + 2 * t + 1);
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
        const double phi = multiquadric(dx, dy * dy, radiusSquared_[j]);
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
