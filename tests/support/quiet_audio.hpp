#pragma once

// Points ALSA at its null device (samples discarded, not paced): the real PortAudio path without
// a sound card and without waiting for the speech in real time. Must run before PortAudio starts
// in the process (each test runs in a process of its own).

#include <cstdlib>
#include <fstream>

#include "support/temp_dir.hpp"

namespace rosto::test {

// ALSA reads its own alsa.conf, then ours; HOME and XDG_CONFIG_HOME point into the test's folder
// so that a user's ~/.asoundrc (which alsa.conf loads) cannot define a device the test does not
// expect.
inline void useAlsaConfigFile(const std::filesystem::path& dir, const std::filesystem::path& conf) {
    ::setenv("ALSA_CONFIG_PATH", ("/usr/share/alsa/alsa.conf:" + conf.string()).c_str(), 1);
    ::setenv("HOME", dir.c_str(), 1);
    ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
}

inline void useAlsaNullDevice(const TempDir& dir) {
    std::ofstream(dir.path() / "null.conf")
        << "pcm.!default { type null }\nctl.!default { type hw card 0 }\n";
    useAlsaConfigFile(dir.path(), dir.path() / "null.conf");
}

// Points ALSA at a sound card that does not exist: the player finds no device and goes on
// against the wall clock (speech as long as it really lasts), with one warning.
inline void useNoSoundCard(const TempDir& dir) {
    std::ofstream(dir.path() / "none.conf")
        << "pcm.!default { type hw card 42 }\nctl.!default { type hw card 42 }\n";
    useAlsaConfigFile(dir.path(), dir.path() / "none.conf");
}

}  // namespace rosto::test
