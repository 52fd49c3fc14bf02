#pragma once

// The customer of demo mode (shop windows, fairs, soak tests): it reads the screen the engine
// shows and answers as a person would, by touch, a moment after the attendant has finished
// speaking: options in turn, fictional input typed key by key on the on-screen keypad or
// keyboard and confirmed, and after a dozen actions the shortest way to the goodbye, so that
// every pass ends on the welcome screen.

#include <map>
#include <string>
#include <vector>

#include "rosto/core/clock.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::kiosk {

// What the demo customer touches next.
struct DemoAction {
    enum class Kind {
        Wait,
        Arrive,       // a touch on the face: the next customer walks up
        Choose,       // the option reply.choices[choice]
        Type,         // the key of `character`
        Confirm,      // Confirmar
        BackToStart,  // the hand-off screen's way back
    };
    Kind kind = Kind::Wait;
    size_t choice = 0;
    char character = 0;
};

class DemoCustomer {
  public:
    static constexpr core::Seconds kPause{1.5};       // reading the screen before acting
    static constexpr core::Seconds kKeystroke{0.25};  // a person types about four keys a second
    static constexpr int kActionsPerPass = 14;

    explicit DemoCustomer(const dialogue::Script& script);

    // What to do at `t` on the screen `reply` shows, the attendant silent; Wait when it is not
    // yet time.
    DemoAction next(const dialogue::Reply& reply, const dialogue::Engine& engine, core::Seconds t);

  private:
    const dialogue::Script& script_;
    std::map<std::string, int> stepsToAnEnd_;
    core::Seconds nextAt_{2};
    std::string typing_;  // characters still to type, in turn, then Confirmar
    bool confirming_ = false;
    size_t turn_ = 0;
    int actions_ = 0;  // in this pass
};

}  // namespace rosto::kiosk
