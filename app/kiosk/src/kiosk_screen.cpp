// What the screen shows: the face (the mouth on the audio clock, blinks and breath), the
// caption with the word being spoken, the buttons and the entry field.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <tuple>

#include "entry.hpp"
#include "kiosk_impl.hpp"
#include "rosto/synth/expression.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::kiosk {

namespace {
// around a blink, the time kept clear of a viseme a lip reader needs
constexpr double kBlinkMarginMs = 60;
}  // namespace

// The mouth on the audio clock while speaking (and while it closes after a stop), at rest
// otherwise; blinks and breath always.
void Kiosk::Impl::updateFace(core::Seconds t) {
    pose.reset();
    if (speech.utterance() != nullptr) {
        // the frame shows what will be heard when it reaches the screen, one drawing later
        if ((pose = sync.draw(sync.estimatedLead(), mouth))) {
            ++mouthVersion;
        }
        noteHeardAll();
    }
    frame.face = &base->face;
    frame.faceVersion = 1;
    // without a pose, the base face's own mouth is the rest pose
    frame.mouth =
        pose ? ui::FaceLayer{&mouth, mouthVersion, base->cropX, base->cropY} : ui::FaceLayer{};
    // no blink starts while a viseme a lip reader needs is on the mouth or about to be
    const bool mayBlink =
        !pose || !lipReadingKeyWithin(sync.track(), *in.tables, pose->count() - kBlinkMarginMs,
                                      pose->count() + IdleLife::kBlinkS * 1000 + kBlinkMarginMs);
    const bool blink = idle.eyesClosed(t.count(), mayBlink) && !base->eyesClosed.pixels.empty();
    frame.eyes =
        blink ? ui::FaceLayer{&base->eyesClosed, 1, base->eyesX, base->eyesY} : ui::FaceLayer{};
    frame.faceZoom = IdleLife::breathZoom(t.count());
    frame.movedFace = nullptr;
    if ((o.headMotion || o.expressions) && !customer.curtain) {  // nothing drawn behind it
        liveFace(t);
    }
}

void Kiosk::Impl::updateHeadPose(core::Seconds t) {
    const double amplitude = customer.lipReading ? kLipReadingHeadMotion : 1.0;
    const synth::Utterance* u = speech.utterance();
    if (u == nullptr) {
        headPose = synth::idleSway(t.count(), amplitude);
    } else {
        // after the sound, the utterance's clock runs on (the wall clock's): the last nod ends
        const core::Millis ms = pose ? *pose : sync.mediaTime() + sync.estimatedLead();
        const bool fresh = headMotionOf != speech.count() || headMotionAmplitude != amplitude;
        if (fresh) {
            headMotion.emplace(synth::HeadMotion::of(*u, amplitude));
            headMotionOf = speech.count();
            headMotionAmplitude = amplitude;
            headMotionStopped = false;
        }
        const bool stops = sync.interrupted() && !headMotionStopped;
        if (stops) {  // a barge-in: the phrase ends here, with a nod
            headMotion = headMotion->stoppedAt(ms.count());
            headMotionStopped = true;
        }
        if (headLog && (fresh || stops)) {
            *headLog << "phrase_ends\t" << headMotionOf << '\t';
            for (const double end : headMotion->phraseEnds()) {
                *headLog << (end == headMotion->phraseEnds().front() ? "" : ",") << end;
            }
            *headLog << '\n';
        }
        headPose = headMotion->at(ms.count(), t.count());
        if (headLog) {
            *headLog << t.count() << '\t' << headMotionOf << '\t' << ms.count();
        }
    }
    if (headLog) {
        if (u == nullptr) {
            *headLog << t.count() << "\t-\t-";
        }
        *headLog << '\t' << headPose.rotationDeg << '\t' << headPose.dx << '\t' << headPose.dy
                 << '\t' << headPose.scale;  // the gaze ends the line (liveFace)
    }
}

void Kiosk::Impl::updateExpression(core::Seconds t) {
    shownExpression = expression.at(t.count());
    // the lip-reading mode keeps the visemes as they are: the mouth takes little of the mood
    shownExpression.mouth = customer.lipReading ? kLipReadingHeadMotion : 1.0;
}

// The eyes on the customer; toward the panel a moment when options or an entry appear there.
void Kiosk::Impl::updateGaze(core::Seconds t) {
    if (eyeMap.empty()) {
        return;
    }
    if (glanceDue && !layout.panel.empty() && !frame.faceSource.empty()) {
        // where the eyes are on the screen: compose() placed the shown face's pixels there
        double x = 0, y = 0;
        for (const synth::EyeMap::Opening& eye : eyeMap.openings()) {
            x += eye.centre.x / static_cast<double>(eyeMap.openings().size());
            y += eye.centre.y / static_cast<double>(eyeMap.openings().size());
        }
        const ui::Rect& from = frame.faceSource;
        const ui::Rect& to = frame.faceRect;
        const double eyesX = to.x + (x - from.x) * to.width / from.width;
        const double eyesY = to.y + (y - from.y) * to.height / from.height;
        const ui::Rect& p = layout.panel;
        gaze.glance({p.x + p.width / 2.0 - eyesX, p.y + p.height / 2.0 - eyesY}, t.count());
    }
    glanceDue = false;
    shownGaze = gaze.at(t.count());
}

// The face as one picture: the mouth and a blink laid on, the eyes turned, the expression, the
// head moved.
void Kiosk::Impl::liveFace(core::Seconds t) {
    headPose = {};
    shownGaze = {};
    if (o.headMotion) {
        updateHeadPose(t);
        updateGaze(t);
        if (headLog) {
            *headLog << '\t' << shownGaze.x << '\t' << shownGaze.y << '\n';
        }
    }
    if (frame.eyes.image != nullptr) {
        shownGaze = {};  // the lids are shut over wherever the eyes look
    }
    shownExpression = {};
    if (o.expressions) {
        updateExpression(t);
    }
    // at rest the sway moves a hundredth of a pixel a frame: drawn again only once it shows
    const std::pair<unsigned long, bool> layers{frame.mouth.image != nullptr ? mouthVersion : 0,
                                                frame.eyes.image != nullptr};
    const auto near = [](const synth::Expression& a, const synth::Expression& b) {
        return std::abs(a.smile - b.smile) + std::abs(a.attentive - b.attentive) +
                   std::abs(a.concern - b.concern) + std::abs(a.mouth - b.mouth) <
               0.01;
    };
    // the eyes rest on each fixation: the same gaze, exactly, between saccades
    const bool sameGaze = shownGaze.x == movedGaze.x && shownGaze.y == movedGaze.y;
    if (movedLayers == layers && synth::headPoseDistance(headPose, movedPose, headFrame) < 0.2 &&
        near(shownExpression, movedExpression) && sameGaze) {
        frame.movedFace = &movedFace;
        return;
    }
    movedLayers = layers;
    movedPose = headPose;
    movedExpression = shownExpression;
    movedGaze = shownGaze;
    stillFace = base->face;  // into the pixels it already holds
    for (const ui::FaceLayer* layer : {&frame.eyes, &frame.mouth}) {
        if (layer->image != nullptr) {
            synth::blendOver(stillFace, *layer->image, layer->x, layer->y);
        }
    }
    eyeMap.turn(stillFace, shownGaze);
    const synth::RgbaImage* face = &stillFace;
    if (!shownExpression.neutral()) {
        const std::vector<synth::Point2> anchors =
            pose ? synth::poseAt(sync.track(), *base, pose->count()).anchors
                 : std::vector<synth::Point2>{};
        synth::applyExpression(stillFace, shownExpression, synth::featuresOf(*base, anchors),
                               expressedFace);
        face = &expressedFace;
    }
    synth::moveHead(*face, headPose, headFrame, movedFace);
    frame.movedFace = &movedFace;
    frame.movedFaceVersion = ++movedFaceVersion;
}

void Kiosk::Impl::compose(core::Seconds t) {
    // laid out for the presenter as loaded (as --print-layout does); a drawn one shown at its
    // own resolution
    layout = ui::layOut(layoutRequestFor(reply, screen, in.base->face.width, in.base->face.height,
                                         customer.lipReading));
    controls = controlsFor(layout, reply, *in.wording, customer.typed, customer.lipReading);
    const double drawnScale = static_cast<double>(base->face.width) / in.base->face.width;
    const ui::Rect& s = layout.faceSource;
    frame.faceSource = {static_cast<int>(std::lround(s.x * drawnScale)),
                        static_cast<int>(std::lround(s.y * drawnScale)),
                        static_cast<int>(std::lround(s.width * drawnScale)),
                        static_cast<int>(std::lround(s.height * drawnScale))};
    frame.faceRect = layout.face;
    frame.caption = reply.caption;
    frame.highlightOffset = frame.highlightLength = 0;
    const synth::Utterance* speaking = speech.utterance();
    const bool captionSpoken = speaking != nullptr && reply.say == speaking->text;
    if (pose && captionSpoken) {
        for (const auto& w : speaking->words) {
            if (core::Millis(w.startMs) <= *pose) {
                std::tie(frame.highlightOffset, frame.highlightLength) =
                    dialogue::captionSpanOf(reply, w.textOffset, w.textLength);
            }
        }
        frame.captionFocus = frame.highlightOffset;
    } else {
        // said to its end: its last lines stay in view, to be read again
        frame.captionFocus = captionSpoken && speech.heardAll() ? reply.caption.size() : 0;
    }
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    frame.textFontPx = layout.textFontPx;
    frame.buttons.clear();
    for (const Control& c : controls) {
        frame.buttons.push_back(c.view);
        if (t < pressedUntil && c.view.rect.contains(pressedAt.first, pressedAt.second)) {
            frame.buttons.back().pressed = true;
        }
    }
    frame.notice = noticeFor(reply, *in.wording);
    frame.noticeRect = layout.notice;
    frame.entry.reset();
    if (typingAnswer(reply)) {
        const EntryText shown = entryText(*reply.input, customer.typed);
        frame.entry = shown.typed;
        frame.entryToCome = shown.toCome;
        frame.entryRect = layout.entry;
    }
    frame.touchMark.reset();
    if (t < touchMarkUntil) {
        frame.touchMark = pressedAt;
    }
    // the service's own look
    const dialogue::Look& look = in.script->look;
    frame.theme = {look.primary.value_or(ui::palette::kButton),
                   look.accent.value_or(ui::palette::kHighlight),
                   look.background.value_or(ui::palette::kBackdrop)};
    frame.header = in.script->service;
    frame.headerRect = layout.header;
    frame.logo = in.logo;
    frame.logoVersion = 1;
    frame.curtain.reset();
    if (customer.curtain) {  // nothing of the customer's session on the glass
        frame.curtain = in.wording->curtainOn;
        frame.face = nullptr;
        frame.caption.clear();
        frame.buttons.clear();
        frame.entry.reset();
        frame.notice.clear();
        frame.touchMark.reset();
    }
}

// One picture of each screen of the session, taken mid-sentence (the mouth open, a word lit).
void Kiosk::Impl::screenshotOfScreen() {
    const synth::Utterance* speaking = speech.utterance();
    if (o.screenshotDir.empty() || !pose || speaking == nullptr) {
        return;
    }
    const std::string name = screenName();
    if (name == screenshotOfNode || *pose < core::Millis(speaking->audioMs() / 2)) {
        return;
    }
    screenshotOfNode = name;
    char file[64];
    std::snprintf(file, sizeof file, "%02d-", ++screenshots);
    display.saveScreenshot(o.screenshotDir / (file + name + ".png"));
}

// A character the font cannot draw (an emoji pasted into a label) would show as a box: the
// operator hears of it at start, with the place in the script.
void Kiosk::Impl::warnAboutMissingGlyphs() {
    if (!in.warn) {
        return;
    }
    const auto check = [&](const std::string& text, const dialogue::Position& at) {
        if (!display.fontHas(text)) {
            in.warn(at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                    ": the screen's font cannot draw every character of \"" + text +
                    "\"; they will show as boxes");
        }
    };
    for (const auto& n : in.script->nodes) {
        for (size_t i = 0; i < n.say.alternatives.size(); ++i) {
            check(n.say.alternatives[i], i < n.say.at.size() ? n.say.at[i] : n.at);
        }
        for (const auto& option : n.options) {
            check(option.label, option.at);
        }
    }
}

}  // namespace rosto::kiosk
