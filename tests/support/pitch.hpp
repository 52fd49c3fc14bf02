#pragma once

// The fundamental frequency of speech, measured independently of the product's code: the median
// over voiced 40 ms frames of the lag that best correlates each frame with itself (normalised
// autocorrelation, 70-400 Hz; the shortest lag within 10 % of the best, against octave errors).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rosto::test {

inline double medianF0(const std::vector<int16_t>& samples, int rate) {
    const size_t frame = static_cast<size_t>(rate) * 40 / 1000;
    const size_t hop = static_cast<size_t>(rate) * 10 / 1000;
    const size_t minLag = static_cast<size_t>(rate) / 400;
    const size_t maxLag = static_cast<size_t>(rate) / 70;
    std::vector<double> f0;
    for (size_t start = 0; start + frame + maxLag < samples.size(); start += hop) {
        double energy = 0;
        for (size_t i = 0; i < frame; ++i) {
            energy += static_cast<double>(samples[start + i]) * samples[start + i];
        }
        if (std::sqrt(energy / static_cast<double>(frame)) < 800) {
            continue;  // silence or a quiet consonant
        }
        std::vector<double> r(maxLag + 1, 0);
        double best = 0;
        for (size_t lag = minLag; lag <= maxLag; ++lag) {
            double xy = 0, xx = 0, yy = 0;
            for (size_t i = 0; i < frame; ++i) {
                const double x = samples[start + i];
                const double y = samples[start + i + lag];
                xy += x * y;
                xx += x * x;
                yy += y * y;
            }
            r[lag] = xx > 0 && yy > 0 ? xy / std::sqrt(xx * yy) : 0;
            best = std::max(best, r[lag]);
        }
        if (best < 0.75) {
            continue;  // not voiced
        }
        for (size_t lag = minLag; lag <= maxLag; ++lag) {
            const bool peak =
                lag > minLag && lag < maxLag && r[lag] >= r[lag - 1] && r[lag] >= r[lag + 1];
            if (peak && r[lag] >= 0.9 * best) {
                f0.push_back(static_cast<double>(rate) / static_cast<double>(lag));
                break;
            }
        }
    }
    if (f0.empty()) {
        return 0;
    }
    std::nth_element(f0.begin(), f0.begin() + static_cast<long>(f0.size() / 2), f0.end());
    return f0[f0.size() / 2];
}

}  // namespace rosto::test
