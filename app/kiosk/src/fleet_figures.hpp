#pragma once

// The figures a fleet of terminals is watched by, in the Prometheus text format for
// node_exporter's textfile collector: counts since start, no customer data (no slot, no
// sentence; services and outcomes are the script's names).

#include <filesystem>
#include <map>
#include <string>
#include <utility>

namespace rosto::kiosk {

struct FleetFigures {
    struct Calls {
        long count = 0;
        double seconds = 0;  // summed: the mean latency is seconds / count
    };
    long utterances = 0;
    long sessions = 0;
    long handoffs = 0;
    long resets = 0;  // sessions given up after silence
    long lateFrames = 0;
    long wallClockUtterances = 0;  // heard without the sound device: lost or stalled
    double avWorstMs = 0;
    std::map<std::pair<std::string, std::string>, Calls> calls;  // by service and outcome

    std::string text() const;
};

// `text` written to `file` so that a reader never sees half of it (a temporary file beside it,
// then renamed), readable by all (0644: node_exporter is another user); false when it could not
// be written. Not core::writeFileAtomically: its temporary keeps the target's extension, and
// node_exporter's textfile collector would read a half-written "rosto.prom.partial.prom".
bool writeAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace rosto::kiosk
