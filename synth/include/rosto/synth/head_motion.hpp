#pragma once

// The head's motion while it speaks and while it waits (issue 47): a 2-D similarity of the head
// over still shoulders, a function of the utterance's timed phones and of time on the audio
// clock alone, so the same text gives the same motion everywhere (kiosk, export, render). A
// small nod after each phrase (a pause of eSpeak's clause or sentence end, or the end), a slight
// tilt through a question's last phrase, a small lift on stressed vowels, and a slow sway that
// never stops (smooth, 0.1-0.3 Hz, a third of the speaking motion).

#include <cstdint>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/speech.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {

// The head's similarity: a rotation about the neck, a shift (in face heights) and a scale.
// Positive rotation tilts the head to its left (clockwise on the screen), positive dy moves it
// down the screen.
struct HeadPose {
    double rotationDeg = 0;
    double dx = 0, dy = 0;  // fractions of the face's height
    double scale = 1;
    bool still() const { return rotationDeg == 0 && dx == 0 && dy == 0 && scale == 1; }
};

// The bounds no pose goes beyond, whatever the utterance.
inline constexpr double kHeadMaxRotationDeg = 2.0;
inline constexpr double kHeadMaxShift = 0.015;  // of the face's height
inline constexpr double kHeadMaxScale = 0.01;   // ±1 %

class HeadMotion {
  public:
    // `phones` as the speech source timed them (silence as "#"; stress marks kept in the
    // symbols); `question` when the text ends with a question mark; `amplitude` 1 for the
    // kiosk, less for the lip-reading mode, 0 for a still head (every pose exactly still).
    HeadMotion(const Transcription& phones, bool question, double amplitude = 1.0);
    // An utterance's motion: a question when its text ends with "?".
    static HeadMotion of(const Utterance& utterance, double amplitude = 1.0);

    // The pose at `ms` on the utterance's clock, the sway at `swaySeconds` on the caller's (the
    // kiosk's own, so that the sway runs on across utterances without a jump; an export's is the
    // utterance's). Before the speech and after its nods only the sway is left. Always within
    // the bounds above.
    HeadPose at(double ms, double swaySeconds) const;
    HeadPose at(double ms) const { return at(ms, ms / 1000); }

    // When each phrase ends (ms): where the nods are.
    const std::vector<double>& phraseEnds() const { return phraseEnds_; }

    // The motion of the same speech stopped at `ms` (a barge-in): its phrase ends there, with a
    // nod; nothing of what would have come after (no later nod, no question's tilt).
    HeadMotion stoppedAt(double ms) const;

  private:
    double amplitude_;
    bool question_;
    double speechStartMs_ = -1, speechEndMs_ = 0;
    double lastPhraseStartMs_ = 0;
    std::vector<double> phraseEnds_;
    std::vector<double> stresses_;  // the middle of each stressed vowel, ms
};

// The idle sway alone, at `seconds` on any clock: what the head does when nothing is said.
HeadPose idleSway(double seconds, double amplitude = 1.0);

// Where a face's head ends and its shoulders begin: the neck, a little below the chin at its
// lowest (the anchor P5 of the widest-open viseme), the pivot the head turns about; above
// `neckY - band` the head moves whole, below `neckY + band` nothing moves, between the motion
// fades. `height` is the face's, the unit of a pose's shift.
struct HeadFrame {
    Point2 pivot;
    double neckY = 0, band = 0, height = 0;
};
HeadFrame headFrameOf(const ImageBase& base);

// How far (pixels) any point of a `frame.height`-high face moves, at most, from pose `a` to pose
// `b`: a bound, for skipping a redraw that would not show.
double headPoseDistance(const HeadPose& a, const HeadPose& b, const HeadFrame& frame);

// `still` (a whole frame, the mouth already composited) with the head moved by `pose` over the
// still shoulders: each pixel taken, through the inverse similarity weighted by how much of the
// head it is, from `still` (bilinear). A still pose copies `still` byte for byte.
void moveHead(const RgbaImage& still, const HeadPose& pose, const HeadFrame& frame, RgbaImage& out);

}  // namespace rosto::synth
