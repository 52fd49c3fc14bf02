#include "frame_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace rosto::kiosk {

double statusMb(const std::string& field) {
    std::ifstream status("/proc/self/status");
    std::string name;
    while (status >> name) {
        double kb = 0;
        if (name == field + ":" && status >> kb) {
            return kb / 1024;
        }
    }
    return 0;
}

std::string FrameStats::line(int utterances) const {
    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    double mean = 0;
    for (const double v : sorted) {
        mean += v / static_cast<double>(sorted.size());
    }
    const double p99 = sorted.empty() ? 0 : sorted[sorted.size() * 99 / 100];
    const double worst = sorted.empty() ? 0 : sorted.back();
    char text[320];
    std::snprintf(text, sizeof text,
                  "kiosk stats: frames=%zu mean_ms=%.2f p99_ms=%.2f worst_ms=%.2f late=%d "
                  "rss_mb=%.1f rss_anon_mb=%.1f utterances=%d first_frame_ms_worst=%.1f "
                  "av_worst_ms=%.1f\n",
                  sorted.size(), mean, p99, worst, late, statusMb("VmRSS"), statusMb("RssAnon"),
                  utterances, firstFrameWorstMs, avWorstMs);
    return text;
}

}  // namespace rosto::kiosk
