#include "rosto/synth/head_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "rosto/synth/renderer.hpp"
#include "row_warp.hpp"

namespace rosto::synth {

namespace {

// The speaking motion's sizes; the sway is a third of them.
constexpr double kNodDrop = 0.006;        // the head's dip at a nod, face heights
constexpr double kNodScale = 0.003;       // and the chin drawn in a little
constexpr double kNodAfterMs = 80;        // its lowest point after the phrase's end
constexpr double kNodHalfMs = 180;        // its half-width
constexpr double kQuestionTiltDeg = 1.2;  // through a question's last phrase
constexpr double kStressLift = 0.002;     // a stressed vowel lifts the head a little
constexpr double kStressHalfMs = 90;
constexpr double kSpeakingSwayDeg = 0.6;  // the slow turn of a speaking head
constexpr double kPhrasePauseMs = 150;    // a silence this long ends a phrase
constexpr double kSwayDeg = kSpeakingSwayDeg / 3, kSwayShift = 0.002, kSwayScale = 0.002;

double bump(double x) {
    return std::exp(-x * x);
}

// A smooth noise in [-1, 1] from three incommensurate sines between 0.1 and 0.3 Hz.
double sway(double seconds, double phase) {
    constexpr double kTau = 2 * std::numbers::pi;
    return (std::sin(kTau * 0.11 * seconds + phase) +
            std::sin(kTau * 0.17 * seconds + 2.1 * phase) +
            std::sin(kTau * 0.29 * seconds + 0.7 + phase)) /
           3;
}

bool isSilence(std::string_view symbol) {
    return symbol.empty() || symbol == "#" || symbol == "_";
}

}  // namespace

HeadPose idleSway(double seconds, double amplitude) {
    HeadPose p;
    if (amplitude == 0 || !std::isfinite(seconds)) {
        return p;
    }
    p.rotationDeg = amplitude * kSwayDeg * sway(seconds, 0.0);
    p.dx = amplitude * kSwayShift * sway(seconds, 1.3);
    p.dy = amplitude * kSwayShift * 0.6 * sway(seconds, 2.6);
    p.scale = 1 + amplitude * kSwayScale * sway(seconds, 3.9);
    return p;
}

HeadMotion::HeadMotion(const Transcription& phones, bool question, double amplitude)
    : amplitude_(std::clamp(std::isfinite(amplitude) ? amplitude : 0.0, 0.0, 1.0)),
      question_(question) {
    bool speaking = false;
    double phraseStart = 0;
    for (const TimedPhone& p : phones.phones) {
        if (isSilence(p.symbol)) {
            if (speaking && p.durationMs >= kPhrasePauseMs) {
                phraseEnds_.push_back(p.startMs);
                speaking = false;
            }
            continue;
        }
        if (!speaking) {
            phraseStart = p.startMs;
            speaking = true;
        }
        if (speechStartMs_ < 0) {
            speechStartMs_ = p.startMs;
        }
        speechEndMs_ = p.startMs + p.durationMs;
        lastPhraseStartMs_ = phraseStart;
        if (p.symbol.find("\u02c8") != std::string::npos) {  // ˈ, the primary stress
            stresses_.push_back(p.startMs + p.durationMs / 2);
        }
    }
    if (speaking) {
        phraseEnds_.push_back(speechEndMs_);
    }
}

HeadMotion HeadMotion::of(const Utterance& utterance, double amplitude) {
    const std::string& text = utterance.text;
    const size_t last = text.find_last_not_of(" \t\r\n");
    return HeadMotion(utterance.phones, last != std::string::npos && text[last] == '?', amplitude);
}

HeadMotion HeadMotion::stoppedAt(double ms) const {
    HeadMotion m = *this;
    if (!std::isfinite(ms) || ms >= speechEndMs_) {
        return m;
    }
    m.question_ = false;
    std::erase_if(m.phraseEnds_, [ms](double end) { return end >= ms; });
    std::erase_if(m.stresses_, [ms](double s) { return s > ms; });
    if (m.speechStartMs_ >= 0 && ms > m.speechStartMs_) {
        m.phraseEnds_.push_back(ms);
        m.speechEndMs_ = ms;
    } else {  // stopped before a word was said
        m.speechStartMs_ = -1;
        m.speechEndMs_ = 0;
    }
    return m;
}

HeadPose HeadMotion::at(double ms, double swaySeconds) const {
    HeadPose p = idleSway(swaySeconds, amplitude_);
    if (amplitude_ == 0 || !std::isfinite(ms)) {
        return p;
    }
    double nod = 0;
    for (const double end : phraseEnds_) {
        nod += bump((ms - end - kNodAfterMs) / kNodHalfMs);
    }
    nod = std::min(nod, 1.0);
    double lift = 0;
    for (const double s : stresses_) {
        lift = std::max(lift, bump((ms - s) / kStressHalfMs));
    }
    // while speaking, a slow turn, faded in and out over 300 ms
    const double speaking =
        speechStartMs_ < 0
            ? 0
            : std::clamp(std::min(ms - speechStartMs_, speechEndMs_ - ms) / 300 + 0.5, 0.0, 1.0);
    double tilt = 0;
    if (question_ && speechEndMs_ > lastPhraseStartMs_) {
        const double rise = std::clamp((ms - lastPhraseStartMs_) / 400, 0.0, 1.0);
        const double fall = std::clamp(1 - (ms - speechEndMs_ - 300) / 600, 0.0, 1.0);
        tilt = std::min(rise, fall);
    }
    const double a = amplitude_;
    p.rotationDeg +=
        a * (kQuestionTiltDeg * tilt + kSpeakingSwayDeg * speaking * sway(ms / 1000 * 2.7, 0.4));
    p.dy += a * (kNodDrop * nod - kStressLift * lift);
    p.scale -= a * kNodScale * nod;
    p.rotationDeg = std::clamp(p.rotationDeg, -kHeadMaxRotationDeg, kHeadMaxRotationDeg);
    p.dx = std::clamp(p.dx, -kHeadMaxShift, kHeadMaxShift);
    p.dy = std::clamp(p.dy, -kHeadMaxShift, kHeadMaxShift);
    p.scale = std::clamp(p.scale, 1 - kHeadMaxScale, 1 + kHeadMaxScale);
    return p;
}

HeadFrame headFrameOf(const ImageBase& base) {
    HeadFrame f;
    f.height = base.face.height;
    // the chin at its lowest (P5, docs/system.md, in the widest-open viseme), else the crop's
    // bottom; the neck a little below it
    double chin = base.cropY + base.cropHeight();
    if (const auto p5 = base.anchorIndex("P5")) {
        double lowest = -1;
        for (const MouthImage& m : base.mouths) {
            if (*p5 < m.anchors.size()) {
                lowest = std::max(lowest, m.anchors[*p5].y);
            }
        }
        if (lowest >= 0) {
            chin = base.cropY + lowest;
        }
    }
    f.neckY = std::min(base.face.height - 1.0, chin + 0.05 * f.height);
    f.band = 0.04 * f.height;
    f.pivot = {base.cropX + base.cropWidth() / 2.0, f.neckY};
    return f;
}

double headPoseDistance(const HeadPose& a, const HeadPose& b, const HeadFrame& frame) {
    // every point lies within the face's height of the pivot (the pivot is on the face, and
    // the face is no wider than twice its height in any base)
    const double r = 2 * frame.height;
    const double turn = std::abs(a.rotationDeg - b.rotationDeg) * std::numbers::pi / 180;
    return (turn + std::abs(a.scale - b.scale)) * r +
           std::hypot(a.dx - b.dx, a.dy - b.dy) * frame.height;
}

void moveHead(const RgbaImage& still, const HeadPose& pose, const HeadFrame& frame,
              RgbaImage& out) {
    if (out.width != still.width || out.height != still.height) {
        out = RgbaImage(still.width, still.height);
    }
    if (pose.still()) {
        out.pixels = still.pixels;
        return;
    }
    // the inverse of: scale and rotate about the pivot, then shift
    const double a = -pose.rotationDeg * std::numbers::pi / 180;
    const double c = std::cos(a) / pose.scale, s = std::sin(a) / pose.scale;
    const double tx = pose.dx * frame.height, ty = pose.dy * frame.height;
    detail::RowWarp warp(still);
    const size_t rowBytes = static_cast<size_t>(still.width) * 4;
    for (int y = 0; y < still.height; ++y) {
        // how much of the head this row is: 1 above the neck's band, 0 below it
        const double t = frame.band > 0 ? (frame.neckY + frame.band - y) / (2 * frame.band)
                                        : (y <= frame.neckY ? 1 : 0);
        const double w = hermiteEase(std::clamp(t, 0.0, 1.0));
        if (w <= 0) {
            std::copy_n(still.at(0, y), rowBytes, out.at(0, y));
            continue;
        }
        // the source is affine along the row, so the warp's nodes carry it exactly
        warp.row(
            y, 0, still.width,
            [&](double x, double yy) {
                const double qx = x - tx - frame.pivot.x, qy = yy - ty - frame.pivot.y;
                const Point2 from{frame.pivot.x + c * qx - s * qy, frame.pivot.y + s * qx + c * qy};
                return Point2{x + w * (from.x - x), yy + w * (from.y - yy)};
            },
            out);
    }
}

}  // namespace rosto::synth
