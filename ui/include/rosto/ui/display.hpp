#pragma once

// The kiosk's screen, behind an SDL-free interface: a window (full screen, or a size), one
// frame drawn at a time from plain values, screenshots, and input translated into the
// product's own events. All SDL2, SDL2_image and SDL2_ttf code is in src/sdl_display.cpp.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rosto/synth/image.hpp"
#include "rosto/ui/keys.hpp"
#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

namespace rosto::ui {

enum class ButtonStyle {
    Option,   // a menu's option, Sim / Não, a number to choose: blue, its key in a yellow badge
    Utility,  // the attendant's own buttons
    Key,      // a character on the on-screen keypad or keyboard
    Correct,  // Corrigir: yellow
    Cancel,   // Cancelar: red
    Confirm,  // Confirmar: green
};

struct ButtonView {
    Rect rect;
    std::string label;  // a label too wide for one line takes two
    std::string badge;  // the key that chooses it ("1", "9": the script's), before the label
    ButtonStyle style = ButtonStyle::Option;
    bool enabled = true;   // false: shown greyed, a touch does nothing
    bool pressed = false;  // under the finger now
};

// A picture laid over the face, in face pixels: the mouth being spoken (straight alpha, from
// the renderer's mouth crop) or the eyes closed in a blink.
struct FaceLayer {
    const synth::RgbaImage* image = nullptr;  // nullptr: not shown
    unsigned long version = 0;                // changes when its pixels change
    int x = 0;
    int y = 0;
};

// The colours a service's brand may change; the kiosk's own palette otherwise.
struct Theme {
    Colour button = palette::kButton;        // buttons and the header, white text on them
    Colour highlight = palette::kHighlight;  // an option's key badge, the word being spoken
    Colour backdrop = palette::kBackdrop;
};

// Everything the screen shows at one moment.
struct Frame {
    Theme theme;
    std::string header;                      // the service's name, along the top
    const synth::RgbaImage* logo = nullptr;  // before it, scaled to the header's height
    unsigned long logoVersion = 0;           // changes when the logo's pixels change
    Rect headerRect;
    const synth::RgbaImage* face = nullptr;  // the whole face image at rest
    unsigned long faceVersion = 0;           // changes when the face's pixels change: the
                                             // image goes to the GPU only then
    FaceLayer mouth;                         // streamed: only its rectangle is uploaded
    FaceLayer eyes;                          // blinking
    // The face with those layers laid on and its head moved (the kiosk's head motion): drawn in
    // their place when given, the whole picture uploaded when its version changes.
    const synth::RgbaImage* movedFace = nullptr;
    unsigned long movedFaceVersion = 0;
    double faceZoom = 1;         // breathing: >= 1, about the face's bottom centre
                                 // (the shoulders stay; the head rises a little)
    Rect faceSource;             // the part of the face shown
    Rect faceRect;               // where
    std::string caption;         // the sentence being spoken
    size_t highlightOffset = 0;  // the word being spoken: bytes into caption
    size_t highlightLength = 0;
    size_t captionFocus = 0;  // a byte of the caption kept in view when it does not fit: the
                              // word being spoken, the end once it has all been said
    Rect captionRect;
    int captionFontPx = 32;
    std::vector<ButtonView> buttons;
    int textFontPx = 26;
    std::optional<std::string> entry;  // what was typed, already masked for a secret slot
    std::string entryToCome;           // the places still to be typed: "___.___-__"
    Rect entryRect;
    std::string notice;  // one line on the backdrop: what the entry expects, a status
    Rect noticeRect;
    std::optional<std::pair<int, int>> touchMark;  // where a finger touched (the demo shows it)
    // The privacy curtain: the screen dark but for this line, nothing else of the frame shown.
    std::optional<std::string> curtain;
};

struct InputEvent {
    enum class Kind { Key, Letter, Touch, Quit };
    Kind kind = Kind::Key;
    ui::Key key = ui::Key::Escape;  // Kind::Key
    int x = 0;                      // touch or click, in screen pixels
    int y = 0;
    char character = 0;  // Kind::Letter: 'A'-'Z', from a keyboard
};

class Display {
  public:
    struct Options {
        int width = 0;  // 0: full screen at the display's own resolution
        int height = 0;
        std::string title = "Rosto";
        std::filesystem::path font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
        // A customer's terminal: the keyboard grabbed by the window (the desktop's shortcuts do
        // not reach the window manager) and a request to close it (Alt+F4, the window manager)
        // ignored; the operator stops the kiosk with a signal (systemctl stop).
        bool lockedDown = false;
    };

    // Opens the window; std::runtime_error with a message that says how to run without a
    // display when there is none.
    explicit Display(const Options& options);
    ~Display();
    Display(const Display&) = delete;
    Display& operator=(const Display&) = delete;

    // The screen's size in pixels, at the 96-dpi reference: what a display reports of its density
    // is often wrong, so the real size comes from the operator (kiosk.conf's screen_inches).
    Screen screen() const;
    // The refresh rate the window's display reports, in Hz; 0 where it does not say.
    double refreshHz() const;
    // Draws `frame` and shows it (waits for the display's refresh where vsync is on).
    void show(const Frame& frame);
    // The last frame shown, as a PNG (drawn into a texture of our own, so it works with every
    // video driver, full screen or not).
    void saveScreenshot(const std::filesystem::path& file) const;
    // Whether the font draws every character of `text` (UTF-8).
    bool fontHas(const std::string& text) const;
    // The width `text` takes at `fontPx`, for fitting labels.
    int textWidth(const std::string& text, int fontPx) const;
    // The lines a button label is drawn in, for a button `width` pixels wide.
    std::vector<std::string> labelLines(const ButtonView& button, int fontPx) const;
    // What the customer did since the last call. The mouse pointer shows while the mouse moves
    // and hides again a few seconds later.
    std::vector<InputEvent> poll();
    // The last frame shown, as RGBA rows (width × height × 4 bytes), for recording.
    void capture(std::vector<uint8_t>& rgba) const;

    // Puts a key press or a finger on the glass (normalised 0..1) into SDL's own event queue,
    // as the hardware would: for tests and the demo mode, through the same translation as real
    // input.
    void simulateKey(Key key);
    void simulateLetter(char letter);  // 'A'-'Z'
    // A touch at screen pixels (x, y), as a finger's.
    void simulateTouchAt(int x, int y);
    void simulateTouch(double x, double y);
    // What Alt+F4 or the window manager's close button sends.
    void simulateCloseRequest();

  private:
    void open(const Options& options);
    void drawFrame(const Frame& frame);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rosto::ui
