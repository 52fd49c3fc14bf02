#pragma once

// Points ALSA at its null device (samples discarded, not paced): the real PortAudio path without
// a sound card and without waiting for the speech in real time. Must run before PortAudio starts
// in the process (each test runs in a process of its own).

#include <cstdlib>
#include <fstream>

#include "support/temp_dir.hpp"

namespace rosto::test {

inline void useAlsaNullDevice(const TempDir& dir) {
    std::ofstream(dir.path() / "null.conf")
        << "pcm.!default { type null }\nctl.!default { type hw card 0 }\n";
    ::setenv("ALSA_CONFIG_PATH",
             ("/usr/share/alsa/alsa.conf:" + (dir.path() / "null.conf").string()).c_str(), 1);
}

// Points ALSA at a sound card that does not exist: the player finds no device and goes on
// against the wall clock (speech as long as it really lasts), with one warning.
inline void useNoSoundCard(const TempDir& dir) {
    std::ofstream(dir.path() / "none.conf")
        << "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n";
    ::setenv("ALSA_CONFIG_PATH",
             ("/usr/share/alsa/alsa.conf:" + (dir.path() / "none.conf").string()).c_str(), 1);
}

}  // namespace rosto::test
