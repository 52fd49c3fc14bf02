#pragma once

// The operator's kiosk configuration (/etc/rosto/kiosk.conf on a terminal): the script and the
// presenter, the volume, the screen and spoken navigation, the host (its CA, certificate,
// proxy), the terminal's name and the fleet figures. "KEY VALUE" lines, ';' comment lines.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace rosto::kiosk {

// Volume steps on screen and keys: 3 dB each, from -21 dB to full.
inline constexpr int kVolumeLevels = 8;
inline constexpr int kDefaultVolumeLevel = 6;

struct KioskConfig {
    std::filesystem::path script;   // relative names are relative to the file's folder
    std::string presenter;          // "" or "default": the script's own, else an image base folder
    int volumeLevel = 0;            // 1..8; 0: the default
    double screenInches = 0;        // the screen's diagonal; 0: unknown (the 96-dpi reference)
    bool spokenNavigation = false;  // each session starts with spoken navigation on
    bool keyClick = false;          // a click for each on-screen key touched
    bool headMotion = true;         // the head and eyes move; off: only the mouth moves
    bool expressions = true;        // the face's expression follows the screen's mood
    // The terminal's host for a script's calls (docs/host-api.md): an https:// URL with its CA
    // (and the terminal's certificate and key for mutual TLS), http:// to loopback, or
    // unix:/path; "" answers them from the script's demo data. Relative files are relative to
    // the configuration's folder.
    std::string host;
    std::filesystem::path hostCa, hostCert, hostKey;
    bool hostSystemCa = false;  // "host_ca system": the system's CA store, said explicitly
    std::string hostProxy;   // "host_proxy URL": the only proxy calls go through; none by default
    std::string terminalId;  // sent with every call; default: the machine's host name
    std::filesystem::path metricsFile;  // the fleet figures, for node_exporter; "" none
    std::filesystem::path file;         // where it was read
    std::map<std::string, int> lineOf;  // the line each key was given on
};

// InputError naming `file` and the line for an unknown key, a repeated one, a value out of range
// or no script at all.
KioskConfig parseKioskConfig(std::string_view content, const std::filesystem::path& file);

}  // namespace rosto::kiosk
