#include "rosto/playback/playback.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace rosto::playback {

void AvStats::add(double lagMs) {
    if (frames == 0) {
        minLagMs = maxLagMs = lagMs;
    }
    meanLagMs += (lagMs - meanLagMs) / (frames + 1);
    minLagMs = std::min(minLagMs, lagMs);
    maxLagMs = std::max(maxLagMs, lagMs);
    if (std::abs(lagMs) > std::abs(worstLagMs)) {
        worstLagMs = lagMs;
    }
    ++frames;
}

AvStats playWithFace(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                     const synth::ImageBase& base, synth::VisemeId rest, AudioClock& player,
                     const PlaybackOptions& options, FrameSink* sink, const Pacing& pacing) {
    const core::Clock now = pacing.now ? pacing.now : core::Clock(core::steadySeconds);
    const auto sleepUntil = pacing.sleepUntil ? pacing.sleepUntil : [&now](double t) {
        const double wait = t - now();
        if (wait > 0) {
            std::this_thread::sleep_for(std::chrono::duration<double>(wait));
        }
    };
    synth::Renderer renderer(base);
    synth::RgbaImage mouth;
    AvStats stats;
    synth::VisemeTrack shown = track;
    bool interrupted = false;
    const double period = 1.0 / options.refreshHz;
    player.play(utterance);
    double refresh = std::ceil(now() / period) * period;
    // A hard stop in case the clock never advances (it must not hang the kiosk).
    const double deadline = now() + (track.endMs + options.restRampMs) / 1000 + 5;
    // The audio clock leads while there is sound; after it (the end, or a barge-in's fade) the
    // video finishes its movement against the wall clock.
    double finishedAt = -1;
    double heardAtFinish = 0;
    double previousMs = 0;
    const auto mediaMs = [&] {
        if (finishedAt < 0 && player.finished()) {
            finishedAt = now();
            heardAtFinish = player.heardMs();
        }
        return finishedAt < 0 ? player.heardMs() : heardAtFinish + (now() - finishedAt) * 1000;
    };
    while (now() < deadline) {
        const double t = mediaMs();
        if (options.bargeInAtMs && !interrupted && t >= *options.bargeInAtMs) {
            player.stop();
            shown = synth::interruptedAt(track, t, rest, options.restRampMs);
            interrupted = true;
        }
        if (t >= shown.endMs) {
            break;
        }
        // The frame goes on screen at the next refresh: render it for the media time then.
        refresh += period;
        while (refresh < now()) {
            refresh += period;  // a late frame is dropped, never shown stale
        }
        // Extrapolate to the refresh only while the audio clock runs: a device that stalls
        // (PulseAudio does at stream start, for a second or two) must not be overtaken by the face.
        // While it stands still nothing is heard, so there is no sync to measure either.
        const bool running = t > previousMs || finishedAt >= 0;
        previousMs = t;
        const double frameMs = running ? t + (refresh - now()) * 1000 : t;
        renderer.renderMouth(synth::poseAt(shown, base, frameMs), mouth);
        sleepUntil(refresh);
        if (sink != nullptr) {
            sink->present(mouth);
        }
        if (running && finishedAt < 0 &&
            !player.finished()) {  // lag means something only while sound plays
            stats.add(frameMs - player.heardMs());
        }
    }
    return stats;
}

}  // namespace rosto::playback
