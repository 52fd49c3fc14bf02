#include "rosto/playback/playback.hpp"

#include <chrono>
#include <cmath>
#include <thread>

namespace rosto::playback {

AvStats playWithFace(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                     const synth::ImageBase& base, synth::VisemeId rest, AudioClock& player,
                     const PlaybackOptions& options, FrameSink* sink, const Pacing& pacing) {
    const core::Clock now = pacing.now ? pacing.now : core::Clock(core::steadySeconds);
    const auto sleepUntil = pacing.sleepUntil ? pacing.sleepUntil : [&now](core::Seconds t) {
        const core::Seconds wait = t - now();
        if (wait > core::Seconds(0)) {
            std::this_thread::sleep_for(wait);
        }
    };
    const core::Seconds period = core::framePeriodAt(options.refreshHz);
    SpeechInSync sync(base, rest, player, now, options.restRamp, period);
    synth::RgbaImage mouth;
    sync.start(utterance, track);
    core::Seconds refresh = std::ceil(now() / period) * period;
    // A hard stop in case the clock never advances (it must not hang the kiosk).
    const core::Seconds deadline =
        now() + core::Millis(track.endMs) + options.restRamp + core::Seconds(5);
    while (now() < deadline) {
        if (options.bargeInAt && !sync.interrupted() && sync.mediaTime() >= *options.bargeInAt) {
            sync.interrupt();
        }
        // The frame goes on screen at the next refresh: render it for the media time then.
        refresh += period;
        while (refresh < now()) {
            refresh += period;  // a late frame is dropped, never shown stale
        }
        if (!sync.draw(refresh - now(), mouth)) {
            break;
        }
        sleepUntil(refresh);
        if (sink != nullptr) {
            sink->present(mouth);
        }
        sync.shown();
    }
    return sync.stats();
}

}  // namespace rosto::playback
