#pragma once

// Everything the customer can touch on one screen, each with what it does: the options (a
// menu's, Sim / Não, a small range, the hand-off's way back), the keys of the on-screen keypad
// or keyboard, the attendant's own buttons. The screen draws them, a touch is looked up in
// them, the demo customer and --print-layout find their places in them: one list for all.

#include <string>
#include <vector>

#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/secret.hpp"
#include "rosto/dialogue/wording.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/layout.hpp"

namespace rosto::kiosk {

struct Control {
    enum class Does {
        Choose,       // reply.choices[choice]
        Type,         // `character`
        Correct,      // one character back
        Cancel,       // back out: the start, every slot cleared
        Confirm,      // what was typed is the answer
        BackToStart,  // the hand-off screen's way back
        Back,         // Voltar: the question before this one
        Repeat,
        VolumeDown,
        VolumeUp,
        LipReading,
    };
    Does does = Does::Choose;
    size_t choice = 0;
    char character = 0;
    ui::ButtonView view;

    // "option", "key" or "utility", as --print-layout names them.
    const char* element() const;
};

// The layout a reply is shown in.
ui::LayoutRequest layoutRequestFor(const dialogue::Reply& reply, const ui::Screen& screen,
                                   int faceWidth, int faceHeight, bool lipReading);

// The controls of `reply` laid out in `layout`, the keys enabled by what `typed` can still
// take.
std::vector<Control> controlsFor(const ui::Layout& layout, const dialogue::Reply& reply,
                                 const dialogue::Wording& wording,
                                 const dialogue::SecretString& typed, bool lipReading);

// The notice at the top of the panel: what an entry expects, the hand-off's status.
std::string noticeFor(const dialogue::Reply& reply, const dialogue::Wording& wording);

}  // namespace rosto::kiosk
