// What the screen shows: the face (the mouth on the audio clock, blinks and breath), the
// caption with the word being spoken, the buttons and the entry field.

#include <algorithm>
#include <cstdio>

#include "kiosk_impl.hpp"

namespace rosto::kiosk {

// The mouth on the audio clock while speaking (and while it closes after a stop), at rest
// otherwise; blinks and breath always.
void Kiosk::Impl::updateFace(core::Seconds t) {
    pose.reset();
    if (speaking) {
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
    const bool blink = idle.eyesClosed(t.count()) && !base->eyesClosed.pixels.empty();
    frame.eyes =
        blink ? ui::FaceLayer{&base->eyesClosed, 1, base->eyesX, base->eyesY} : ui::FaceLayer{};
    frame.faceZoom = IdleLife::breathZoom(t.count());
}

void Kiosk::Impl::compose() {
    ui::LayoutRequest request;
    request.screen = screen;
    request.faceWidth = base->face.width;
    request.faceHeight = base->face.height;
    request.options = static_cast<int>(std::min<size_t>(reply.choices.size(), 8));
    request.entryField = reply.input && reply.choices.empty();
    request.lipReading = lipReading;
    layout = ui::layOut(request);
    frame.faceSource = layout.faceSource;
    frame.faceRect = layout.face;
    frame.caption = reply.caption;
    frame.highlightOffset = frame.highlightLength = 0;
    const bool captionSpoken = speaking && reply.caption == speaking->text;
    if (pose && captionSpoken) {
        for (const auto& w : speaking->words) {
            if (core::Millis(w.startMs) <= *pose) {
                frame.highlightOffset = w.textOffset;
                frame.highlightLength = w.textLength;
            }
        }
        frame.captionFocus = frame.highlightOffset;
    } else {
        // said to its end: its last lines stay in view, to be read again
        frame.captionFocus = captionSpoken && heardAll ? reply.caption.size() : 0;
    }
    frame.captionRect = layout.captions;
    frame.captionFontPx = layout.captionFontPx;
    frame.textFontPx = layout.textFontPx;
    frame.buttons.clear();
    for (size_t i = 0; i < layout.options.size(); ++i) {
        frame.buttons.push_back(
            {layout.options[i].rect, reply.choices[i].label, layout.options[i].sideKey});
    }
    const dialogue::Wording& words = *in.wording;
    frame.buttons.push_back({layout.repeat, words.repeat, ""});
    frame.buttons.push_back({layout.volumeDown, words.volumeDown, ""});
    frame.buttons.push_back({layout.volumeUp, words.volumeUp, ""});
    frame.buttons.push_back(
        {layout.lipReadingToggle, lipReading ? words.lipReadingOn : words.lipReading, ""});
    frame.entry.reset();
    if (request.entryField) {
        std::string shown;
        for (const char c : typed) {
            shown += reply.input->secret ? std::string("•") : std::string(1, c);
        }
        frame.entry = shown;
        frame.entryRect = layout.entry;
    }
}

// One picture of each screen of the session, taken mid-sentence (the mouth open, a word lit).
void Kiosk::Impl::screenshotOfScreen() {
    if (o.screenshotDir.empty() || !pose || !speaking) {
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
