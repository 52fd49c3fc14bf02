#pragma once

// The customer at the terminal and what is theirs on it: what they are typing and the settings
// they chose for themselves (lip-reading, spoken navigation, the curtain, the volume). Every way
// a session ends goes through end(), so that the next customer meets the operator's settings
// and nothing of this one.

#include "rosto/dialogue/secret.hpp"

namespace rosto::kiosk {

class CustomerSession {
  public:
    // The operator's settings, each session's start: spoken navigation on (a headphone
    // terminal) or off, and the volume level.
    CustomerSession(bool spokenNavigationAtStart, int volumeAtStart)
        : spokenNavigation(spokenNavigationAtStart),
          volume(volumeAtStart),
          startSpokenNavigation_(spokenNavigationAtStart),
          startVolume_(volumeAtStart) {}

    // A customer is served from the first reply that leaves the welcome screen. A headphone
    // terminal's sessions start with the curtain down: the voice guides, and nothing of the
    // session is on the glass for a passer-by (the welcome screen stays lit, to be found).
    void begin() {
        if (!underWay_) {
            underWay_ = true;
            curtain = curtain || startSpokenNavigation_;  // one the customer lowered stays
        }
    }
    bool underWay() const { return underWay_; }
    // The session is over (a goodbye, the time to answer run out, Cancelar, a hand-off given
    // up): what was typed is wiped, the settings are the operator's again. False when no
    // session was under way.
    bool end() {
        if (!underWay_) {
            return false;
        }
        underWay_ = false;
        dialogue::wipe(typed);
        lipReading = false;
        spokenNavigation = startSpokenNavigation_;
        curtain = false;
        volume = startVolume_;
        return true;
    }
    dialogue::SecretString typed = dialogue::secretHolder();  // being typed, not yet sent
    bool lipReading = false;
    bool spokenNavigation = false;  // everything on the screen also said
    bool curtain = false;           // the screen blanked, the voice going on
    int volume = 0;

  private:
    bool underWay_ = false;
    bool startSpokenNavigation_ = false;
    int startVolume_ = 0;
};

}  // namespace rosto::kiosk
