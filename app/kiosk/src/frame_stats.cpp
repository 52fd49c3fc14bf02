#include "frame_stats.hpp"

#include <algorithm>
#include <cstdio>

#include "rosto/core/process.hpp"

namespace rosto::kiosk {

double statusMb(const std::string& field) {
    return core::processStatusKb(field) / 1024;
}

namespace {

struct Summary {
    size_t count = 0;
    double mean = 0, p99 = 0, worst = 0;
};

Summary summarise(std::vector<double> values) {
    Summary s;
    std::sort(values.begin(), values.end());
    s.count = values.size();
    for (const double v : values) {
        s.mean += v / static_cast<double>(values.size());
    }
    if (!values.empty()) {
        s.p99 = values[values.size() * 99 / 100];
        s.worst = values.back();
    }
    return s;
}

}  // namespace

std::string FrameStats::line(int utterances, int passes) const {
    const Summary frames = summarise(frameMs);
    const Summary first = summarise(firstFrameMs);
    const Summary av = summarise(avMs);
    char text[400];
    std::snprintf(text, sizeof text,
                  "kiosk stats: frames=%zu mean_ms=%.2f p99_ms=%.2f worst_ms=%.2f late=%d "
                  "rss_mb=%.1f rss_anon_mb=%.1f utterances=%d first_frame_ms_worst=%.1f "
                  "first_frame_ms_mean=%.1f av_worst_ms=%.1f av_p99_ms=%.1f av_mean_ms=%.1f "
                  "wall_clock_utterances=%d passes=%d\n",
                  frames.count, frames.mean, frames.p99, frames.worst, late, statusMb("VmRSS"),
                  statusMb("RssAnon"), utterances, first.worst, first.mean, av.worst, av.p99,
                  av.mean, wallClockUtterances, passes);
    return text;
}

}  // namespace rosto::kiosk
