#pragma once

// The kiosk's figures, for --stats: frame times, late frames, speech latency, how far the sound
// and the mouth drift apart, and memory.

#include <string>
#include <vector>

namespace rosto::kiosk {

struct FrameStats {
    std::vector<double> frameMs;       // from one frame's end to the next one's
    int late = 0;                      // more than 1.5 refreshes after the previous frame
    std::vector<double> firstFrameMs;  // the engine's decision to the first frame with sound heard
    std::vector<double> avMs;          // |sound heard − mouth shown| once a frame is presented
    int wallClockUtterances = 0;       // heard on the wall clock: no device, or it stalled

    // "kiosk stats: frames=… mean_ms=… p99_ms=… worst_ms=… late=… rss_mb=… rss_anon_mb=…
    // utterances=… first_frame_ms_worst=… first_frame_ms_mean=… av_worst_ms=… av_p99_ms=…
    // av_mean_ms=… wall_clock_utterances=… passes=…", newline-terminated.
    std::string line(int utterances, int passes) const;
};

// A figure of /proc/self/status in MB ("VmRSS"; "RssAnon": the process's own memory, without
// the shared libraries' code, such as a software GL driver's).
double statusMb(const std::string& field);

}  // namespace rosto::kiosk
