// rosto kiosk --print-layout: where each element of each screen of a script is, as the kiosk
// lays it out, without opening a window.

#include <cmath>
#include <ostream>

#include "controls.hpp"
#include "entry.hpp"
#include "rosto/kiosk/kiosk.hpp"

namespace rosto::kiosk {

namespace {

void printRect(std::ostream& out, const std::string& node, const char* element,
               const std::string& label, const ui::Rect& r) {
    out << node << '\t' << element << '\t' << label << '\t' << r.x << '\t' << r.y << '\t' << r.width
        << '\t' << r.height << '\n';
}

void printScreen(std::ostream& out, const std::string& name, const dialogue::Reply& reply,
                 const dialogue::Wording& wording, const ui::Screen& screen,
                 const synth::ImageBase& base) {
    const ui::Layout layout =
        ui::layOut(layoutRequestFor(reply, screen, base.face.width, base.face.height, false));
    printRect(out, name, "face", "", layout.face);
    printRect(out, name, "caption", "", layout.captions);
    if (typingAnswer(reply)) {
        printRect(out, name, "entry", "", layout.entry);
    }
    for (const Control& c : controlsFor(layout, reply, wording, {}, false)) {
        printRect(out, name, c.element(), c.view.label, c.view.rect);
    }
}

}  // namespace

ui::Screen screenOf(int width, int height, double diagonalInches) {
    ui::Screen s;
    s.width = width;
    s.height = height;
    if (diagonalInches > 0) {
        const double diagonalPx = std::sqrt(double(width) * width + double(height) * height);
        s.pixelsPerMm = diagonalPx / (diagonalInches * 25.4);
    }
    return s;
}

// The welcome screen, each node as it is entered, and the screens a question brings: the
// read-back to confirm ("NODE:confirmar"); and the question before a session is given up
// ("mais_tempo").
void printLayout(const dialogue::Script& script, const dialogue::Wording& wording,
                 const synth::ImageBase& base, const ui::Screen& screen, std::ostream& out) {
    dialogue::Engine engine(script, wording, [] { return 9; });
    dialogue::Reply welcome;
    welcome.caption = wording.invitation;
    printScreen(out, "welcome", welcome, wording, screen, base);
    dialogue::Reply yesNo;
    yesNo.screen = dialogue::Reply::Screen::Menu;
    yesNo.choices = {{"1", wording.yes}, {"2", wording.no}};
    for (const auto& node : script.nodes) {
        const dialogue::Reply reply = engine.preview(node);
        printScreen(out, node.name, reply, wording, screen, base);
        if (node.ask && node.ask->confirm) {
            printScreen(out, node.name + ":confirmar", yesNo, wording, screen, base);
        }
    }
    printScreen(out, "mais_tempo", yesNo, wording, screen, base);
}

}  // namespace rosto::kiosk
