#pragma once

// The face is never a frozen picture: blinks at natural, random intervals and a slow breath,
// as a function of time. Deterministic for a seed, so tests can count blinks.

#include <cstdint>
#include <random>

#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::kiosk {

class IdleLife {
  public:
    static constexpr double kMinBlinkGapS = 3.0;  // every 3-6 s, speaking or not
    static constexpr double kMaxBlinkGapS = 6.0;
    static constexpr double kBlinkS = 0.15;        // the lids closed
    static constexpr double kBreathPeriodS = 4.5;  // about 13 breaths a minute
    static constexpr double kBreathZoom = 0.004;   // the head rises by 0.4 % of the face's height

    explicit IdleLife(uint32_t seed = 20261213) : random_(seed) { nextBlinkAt_ = gap(); }

    // Are the eyes closed at `t` (seconds, never running backwards)? A blink due while
    // `mayStart` is false waits until it is true (a blink under way goes on).
    bool eyesClosed(double t, bool mayStart = true) {
        while (t >= nextBlinkAt_ + kBlinkS) {
            nextBlinkAt_ += gap();
            started_ = false;
        }
        if (t < nextBlinkAt_) {
            return false;
        }
        if (!started_) {
            nextBlinkAt_ = t;  // its whole length from now, whenever it may start
            if (!mayStart) {
                return false;
            }
            started_ = true;
        }
        return true;
    }

    // The face's zoom at `t`: 1 at the end of a breath out, 1 + kBreathZoom at the top.
    static double breathZoom(double t);

  private:
    double gap() {
        return std::uniform_real_distribution<double>(kMinBlinkGapS, kMaxBlinkGapS)(random_);
    }

    std::mt19937 random_;
    double nextBlinkAt_ = 0;
    bool started_ = false;
};

// Whether a key pose of `track` that a lip reader needs ([lip-reading] of the tables) lies
// between `fromMs` and `toMs`: no blink starts over it.
bool lipReadingKeyWithin(const synth::VisemeTrack& track, const synth::PhoneticTables& tables,
                         double fromMs, double toMs);

}  // namespace rosto::kiosk
