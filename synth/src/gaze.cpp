#include "rosto/synth/gaze.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "rosto/synth/renderer.hpp"
#include "row_warp.hpp"

namespace rosto::synth {

namespace {

// A pixel is in an eye's opening when the closed eyes change it by more than this (of 255): the
// iris, the white and the lashes' line, not the skin around.
constexpr int kOpeningDifference = 24;
constexpr size_t kFewestOpeningPixels = 16;  // fewer: a speck of noise, not an eye

// the renderer's ease, held to 0..1 either side
double smoothstep(double s) {
    return hermiteEase(std::clamp(s, 0.0, 1.0));
}

// The value at `fraction` (0..1) of `values` in order (it is reordered).
double quantile(std::vector<int>& values, double fraction) {
    const auto k = static_cast<size_t>(fraction * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

// How deep each pixel of `inside` lies, in steps that cost `across` sideways and `down` up or
// down (two-pass chamfer): 0 outside, the region's border counts as outside.
std::vector<float> depthIn(const std::vector<uint8_t>& inside, int w, int h, double across,
                           double down) {
    const auto a = static_cast<float>(across), b = static_cast<float>(down);
    const auto diagonal = static_cast<float>(std::hypot(across, down));
    // floats: the region may be as large as the face (its size is bounded by the image loader)
    std::vector<float> d(inside.size());
    const auto at = [&](int x, int y) {
        return x < 0 || y < 0 || x >= w || y >= h ? 0.0f : d[static_cast<size_t>(y) * w + x];
    };
    for (size_t k = 0; k < inside.size(); ++k) {
        d[k] = inside[k] ? std::numeric_limits<float>::infinity() : 0.0f;
    }
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float& v = d[static_cast<size_t>(y) * w + x];
            v = std::min({v, at(x - 1, y) + a, at(x, y - 1) + b, at(x - 1, y - 1) + diagonal,
                          at(x + 1, y - 1) + diagonal});
        }
    }
    for (int y = h - 1; y >= 0; --y) {
        for (int x = w - 1; x >= 0; --x) {
            float& v = d[static_cast<size_t>(y) * w + x];
            v = std::min({v, at(x + 1, y) + a, at(x, y + 1) + b, at(x + 1, y + 1) + diagonal,
                          at(x - 1, y + 1) + diagonal});
        }
    }
    return d;
}

// `inside` with its gaps of up to 2 * `reach` rows closed (a dilation and an erosion down each
// column): a line the closed lids draw across the iris, the same dark in both, splits nothing.
void closeDown(std::vector<uint8_t>& inside, int w, int h, int reach) {
    const auto pass = [&](bool dilate) {
        std::vector<uint8_t> out(inside.size());
        for (int x = 0; x < w; ++x) {
            for (int y = 0; y < h; ++y) {
                bool any = false, all = true;
                for (int k = std::max(0, y - reach); k <= std::min(h - 1, y + reach); ++k) {
                    const bool v = inside[static_cast<size_t>(k) * w + x] != 0;
                    any = any || v;
                    all = all && v;
                }
                out[static_cast<size_t>(y) * w + x] = dilate ? any : all;
            }
        }
        inside = std::move(out);
    };
    pass(true);
    pass(false);
}

// `inside` with its holes filled: whatever the region's border cannot reach without crossing it
// (the closed lids' lashes drawn over the open eye would otherwise hold the iris back).
void fillHoles(std::vector<uint8_t>& inside, int w, int h) {
    std::vector<uint8_t> outside(inside.size(), 0);
    std::vector<std::pair<int, int>> todo;
    const auto reach = [&](int x, int y) {
        const size_t k = static_cast<size_t>(y) * w + x;
        if (x >= 0 && y >= 0 && x < w && y < h && !inside[k] && !outside[k]) {
            outside[k] = 1;
            todo.emplace_back(x, y);
        }
    };
    for (int x = 0; x < w; ++x) {
        reach(x, 0);
        reach(x, h - 1);
    }
    for (int y = 0; y < h; ++y) {
        reach(0, y);
        reach(w - 1, y);
    }
    while (!todo.empty()) {
        const auto [x, y] = todo.back();
        todo.pop_back();
        reach(x - 1, y);
        reach(x + 1, y);
        reach(x, y - 1);
        reach(x, y + 1);
    }
    for (size_t k = 0; k < inside.size(); ++k) {
        inside[k] = !outside[k];
    }
}

Gaze bounded(const Gaze& g) {
    const auto hold = [](double v, double bound) {
        return std::isfinite(v) ? std::clamp(v, -bound, bound) : 0.0;
    };
    return {hold(g.x, kGazeMaxX), hold(g.y, kGazeMaxY)};
}

}  // namespace

EyeMap EyeMap::of(const ImageBase& base) {
    EyeMap m;
    const RgbaImage& closed = base.eyesClosed;
    if (closed.pixels.empty() || base.face.pixels.empty()) {
        return m;
    }
    const int x0 = std::max(0, base.eyesX), y0 = std::max(0, base.eyesY);
    const int x1 = std::min(base.face.width, base.eyesX + closed.width);
    const int y1 = std::min(base.face.height, base.eyesY + closed.height);
    const int w = x1 - x0, h = y1 - y0;
    if (w < 8 || h < 4) {
        return m;
    }
    // where the lids close over the eye, the closed eyes laid on as a blink lays them
    std::vector<uint8_t> inside(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const uint8_t* open = base.face.at(x0 + x, y0 + y);
            const uint8_t* shut = closed.at(x0 + x - base.eyesX, y0 + y - base.eyesY);
            int d = 0;
            for (int c = 0; c < 3; ++c) {
                d = std::max(d, std::abs(open[c] - shut[c]));
            }
            inside[static_cast<size_t>(y) * w + x] = d * shut[3] / 255 > kOpeningDifference;
        }
    }
    m.x0_ = x0, m.y0_ = y0, m.width_ = w, m.height_ = h;
    m.across_.assign(inside.size(), 0.0f);
    m.along_.assign(inside.size(), 0.0f);
    closeDown(inside, w, h, 3);
    // one eye in each half of the region
    for (int half = 0; half < 2; ++half) {
        const int from = half * w / 2, to = (half + 1) * w / 2;
        std::vector<int> xs, ys;
        for (int y = 0; y < h; ++y) {
            for (int x = from; x < to; ++x) {
                if (inside[static_cast<size_t>(y) * w + x]) {
                    xs.push_back(x);
                    ys.push_back(y);
                }
            }
        }
        if (xs.size() < kFewestOpeningPixels) {
            continue;
        }
        // from the span between the 5th and the 95th percentiles, as for an ellipse (0.805 of its
        // half-width either side): a stray lash or speck is not an edge
        const double left = quantile(xs, 0.05), right = quantile(xs, 0.95);
        const double top = quantile(ys, 0.05), bottom = quantile(ys, 0.95);
        const Opening o{{(left + right) / 2, (top + bottom) / 2},
                        (right - left + 1) / 0.805,
                        (bottom - top + 1) / 0.805};
        if (o.width < 4 || o.height < 2) {
            continue;
        }
        // this eye's opening: what differs, near where the eye is
        std::vector<uint8_t> eye(inside.size(), 0);
        for (int y = 0; y < h; ++y) {
            for (int x = from; x < to; ++x) {
                const double ex = (x - o.centre.x) / (0.75 * o.width);
                const double ey = (y - o.centre.y) / (0.75 * o.height);
                const size_t k = static_cast<size_t>(y) * w + x;
                eye[k] = inside[k] && ex * ex + ey * ey <= 1;
            }
        }
        fillHoles(eye, w, h);
        // a sideways shift fades over 0.3 of the width towards the corners (never folding the
        // picture at the largest gaze) and within a pixel or two of the lids' edges
        const std::vector<float> depth =
            depthIn(eye, w, h, 1 / (0.3 * o.width), 1 / std::max(1.0, 0.06 * o.height));
        // an up-or-down one moves the iris whole, carries the lids half as much (the upper lid
        // follows the eye) and is gone before the brows and the region's border
        const auto plateau = [](double offset, double flat, double fade) {
            return 1 - smoothstep((std::abs(offset) - flat) / fade);
        };
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const size_t k = static_cast<size_t>(y) * w + x;
                const double border = smoothstep(std::min({x, y, w - 1 - x, h - 1 - y}) / 6.0);
                const double along = border *
                                     plateau(x - o.centre.x, 0.35 * o.width, 0.3 * o.width) *
                                     plateau(y - o.centre.y, 0.3 * o.height, 0.4 * o.height);
                m.across_[k] = std::max(m.across_[k], static_cast<float>(smoothstep(depth[k])));
                m.along_[k] = std::max(m.along_[k], static_cast<float>(along));
            }
        }
        m.openings_.push_back({{x0 + o.centre.x, y0 + o.centre.y}, o.width, o.height});
    }
    if (m.openings_.empty()) {
        return EyeMap{};
    }
    double widths = 0;
    for (const Opening& o : m.openings_) {
        widths += o.width;
    }
    m.unit_ = widths / static_cast<double>(m.openings_.size());
    return m;
}

double EyeMap::across(int x, int y) const {
    x = std::clamp(x, 0, width_ - 1), y = std::clamp(y, 0, height_ - 1);
    return across_[static_cast<size_t>(y) * width_ + x];
}

double EyeMap::along(int x, int y) const {
    x = std::clamp(x, 0, width_ - 1), y = std::clamp(y, 0, height_ - 1);
    return along_[static_cast<size_t>(y) * width_ + x];
}

Point2 EyeMap::shiftAt(double x, double y, const Gaze& g) const {
    const auto pixel = [](double v) { return static_cast<int>(std::lround(v)); };
    const double down = g.y * unit_ * along(pixel(x), pixel(y));
    // the sideways share where the up-or-down shift took the point from
    const double aside = g.x * unit_ * across(pixel(x), pixel(y - down));
    return {aside, down};
}

Point2 EyeMap::moved(Point2 p, const Gaze& g) const {
    if (empty()) {
        return p;
    }
    const Point2 s = shiftAt(p.x - x0_, p.y - y0_, bounded(g));
    return {p.x + s.x, p.y + s.y};
}

void EyeMap::turn(RgbaImage& frame, const Gaze& given) const {
    const Gaze g = bounded(given);
    if (empty() || g.ahead() || frame.width < x0_ + width_ || frame.height < y0_ + height_) {
        return;
    }
    RgbaImage region(width_, height_), turned(width_, height_);
    const size_t rowBytes = static_cast<size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
        std::copy_n(frame.at(x0_, y0_ + y), rowBytes, region.at(0, y));
    }
    detail::RowWarp warp(region);
    for (int y = 0; y < height_; ++y) {
        warp.row(
            y, 0, width_,
            [&](double x, double yy) {
                const Point2 s = shiftAt(x, yy, g);
                return Point2{x - s.x, yy - s.y};
            },
            turned);
        std::copy_n(turned.at(0, y), rowBytes, frame.at(x0_, y0_ + y));
    }
}

Gaze GazePath::shownAt(double seconds) const {
    const double s = hermiteEase(std::clamp((seconds - movedAt_) / kSaccadeS, 0.0, 1.0));
    return {from_.x + (to_.x - from_.x) * s, from_.y + (to_.y - from_.y) * s};
}

void GazePath::moveTo(const Gaze& g, double seconds) {
    from_ = shownAt(seconds);
    to_ = bounded(g);
    movedAt_ = seconds;
}

Gaze GazePath::nextFixation() {
    // from one of their eyes most often to the other, now and then to the mouth and back
    std::uniform_real_distribution<double> unit(0, 1);
    const double r = unit(random_);
    if (fixation_ == 1 || fixation_ == 2) {
        fixation_ = r < 0.65 ? 3 - fixation_ : 3;
    } else {
        fixation_ = r < 0.5 ? 1 : 2;
    }
    std::uniform_real_distribution<double> jitter(-0.006, 0.006);
    const double x = fixation_ == 1 ? -kFaceEyesX : fixation_ == 2 ? kFaceEyesX : 0;
    const double y = fixation_ == 3 ? kFaceMouthY : 0;
    return {x + jitter(random_), y + jitter(random_)};
}

Gaze GazePath::at(double seconds) {
    if (!std::isfinite(seconds)) {
        return shownAt(movedAt_ + kSaccadeS);
    }
    // a clock that jumped far ahead (a kiosk left alone) looks anew once, not at every look missed
    if (seconds - nextFixationAt_ > 10 * kMaxFixationS) {
        nextFixationAt_ = seconds;
    }
    for (;;) {
        // the next of: a fixation, the glance's start, its end
        const bool glancing = glance_ && glance_->started;
        double when = glancing ? glance_->startsAt + kGlanceHoldS : nextFixationAt_;
        const bool starts = glance_ && !glance_->started && glance_->startsAt <= when;
        if (starts) {
            when = glance_->startsAt;
        }
        if (seconds < when) {
            break;
        }
        if (starts) {
            moveTo(glance_->toward, when);
            glance_->started = true;
        } else {  // a fixation on the customer, or back to them after the glance
            moveTo(nextFixation(), when);
            nextFixationAt_ = when + gap();
            if (glancing) {
                glance_.reset();
            }
        }
    }
    return shownAt(seconds);
}

void GazePath::glance(Point2 direction, double seconds) {
    const double length = std::hypot(direction.x, direction.y);
    if (!(length > 0) || !std::isfinite(length) || !std::isfinite(seconds)) {
        return;
    }
    // within the bounds' ellipse, a little inside it
    const Gaze toward{0.9 * kGazeMaxX * direction.x / length,
                      0.9 * kGazeMaxY * direction.y / length};
    if (glance_ && glance_->started) {
        // the glance under way is given up: a fixation that fell due under it comes now, from
        // where the eyes are, not from before it
        nextFixationAt_ = std::max(nextFixationAt_, seconds);
    }
    glance_ = Glance{toward, seconds + kGlanceLatencyS, false};
}

}  // namespace rosto::synth
