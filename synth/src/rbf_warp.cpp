#include "rosto/synth/rbf_warp.hpp"

#include <cmath>
#include <limits>

namespace rosto::synth {

namespace {

double distance(Point2 a, Point2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// Solves M x = rhs for two right-hand sides by Gaussian elimination with partial pivoting.
bool solve(std::vector<std::vector<double>> m, std::vector<double>& u, std::vector<double>& v) {
    const size_t n = m.size();
    double scale = 0;
    for (const auto& row : m) {
        for (const double x : row) {
            scale = std::max(scale, std::abs(x));
        }
    }
    const double tiny = scale * 1e-12;
    for (size_t col = 0; col < n; ++col) {
        size_t pivot = col;
        for (size_t r = col + 1; r < n; ++r) {
            if (std::abs(m[r][col]) > std::abs(m[pivot][col])) {
                pivot = r;
            }
        }
        if (std::abs(m[pivot][col]) <= tiny) {
            return false;
        }
        std::swap(m[pivot], m[col]);
        std::swap(u[pivot], u[col]);
        std::swap(v[pivot], v[col]);
        for (size_t r = col + 1; r < n; ++r) {
            const double f = m[r][col] / m[col][col];
            if (f == 0) {
                continue;
            }
            for (size_t c = col; c < n; ++c) {
                m[r][c] -= f * m[col][c];
            }
            u[r] -= f * u[col];
            v[r] -= f * v[col];
        }
    }
    for (size_t i = n; i-- > 0;) {
        for (size_t c = i + 1; c < n; ++c) {
            u[i] -= m[i][c] * u[c];
            v[i] -= m[i][c] * v[c];
        }
        u[i] /= m[i][i];
        v[i] /= m[i][i];
    }
    return true;
}

}  // namespace

std::optional<RbfWarp> RbfWarp::fit(const std::vector<Point2>& from, const std::vector<Point2>& to,
                                    double smoothing) {
    const size_t n = from.size();
    if (n < 3 || to.size() != n || !(smoothing >= 0) || !std::isfinite(smoothing)) {
        return std::nullopt;
    }
    RbfWarp w;
    w.centres_ = from;
    w.radiusSquared_.resize(n);
    for (size_t j = 0; j < n; ++j) {
        double r = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < n; ++i) {
            if (i != j) {
                r = std::min(r, distance(from[i], from[j]));
            }
        }
        if (r <= 0) {
            return std::nullopt;  // two anchors at the same place
        }
        w.radiusSquared_[j] = r * r;
    }
    // Unknowns: alpha_1..n, a1, a2, a3. Rows 0..n-1: interpolation; rows n..n+2: side conditions.
    const size_t size = n + 3;
    std::vector<std::vector<double>> m(size, std::vector<double>(size, 0));
    std::vector<double> u(size, 0);
    std::vector<double> v(size, 0);
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) {
            const double d = distance(from[i], from[j]);
            m[i][j] = std::sqrt(d * d + w.radiusSquared_[j]);
        }
        m[i][i] += smoothing;
        m[i][n] = 1;
        m[i][n + 1] = from[i].x;
        m[i][n + 2] = from[i].y;
        m[n][i] = 1;
        m[n + 1][i] = from[i].x;
        m[n + 2][i] = from[i].y;
        u[i] = to[i].x;
        v[i] = to[i].y;
    }
    if (!solve(std::move(m), u, v)) {
        return std::nullopt;
    }
    w.alpha_.assign(u.begin(), u.begin() + static_cast<long>(n));
    w.beta_.assign(v.begin(), v.begin() + static_cast<long>(n));
    for (int k = 0; k < 3; ++k) {
        w.a_[k] = u[n + static_cast<size_t>(k)];
        w.b_[k] = v[n + static_cast<size_t>(k)];
    }
    return w;
}

Point2 RbfWarp::operator()(Point2 p) const {
    double x = a_[0] + a_[1] * p.x + a_[2] * p.y;
    double y = b_[0] + b_[1] * p.x + b_[2] * p.y;
    for (size_t j = 0; j < centres_.size(); ++j) {
        const double dx = p.x - centres_[j].x;
        const double dy = p.y - centres_[j].y;
        const double phi = std::sqrt(dx * dx + dy * dy + radiusSquared_[j]);
        x += alpha_[j] * phi;
        y += beta_[j] * phi;
    }
    return {x, y};
}

}  // namespace rosto::synth
