#include "fleet_figures.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <system_error>

namespace rosto::kiosk {

namespace {

void counter(std::string& out, const char* name, const char* help, long value) {
    char line[160];
    std::snprintf(line, sizeof line, "# HELP %s %s\n# TYPE %s counter\n%s %ld\n", name, help, name,
                  name, value);
    out += line;
}

}  // namespace

std::string FleetFigures::text() const {
    std::string out;
    counter(out, "rosto_utterances_total", "Sentences the attendant spoke.", utterances);
    counter(out, "rosto_sessions_total", "Customers served.", sessions);
    counter(out, "rosto_handoffs_total", "Sessions handed to a person.", handoffs);
    counter(out, "rosto_resets_total", "Sessions given up after the customer's silence.", resets);
    counter(out, "rosto_late_frames_total", "Frames shown more than 1.5 refreshes late.",
            lateFrames);
    counter(out, "rosto_audio_device_losses_total",
            "Sentences heard without the sound device (lost or stalled).", wallClockUtterances);
    char line[320];
    std::snprintf(line, sizeof line,
                  "# HELP rosto_av_worst_ms The worst distance of sound and mouth since start.\n"
                  "# TYPE rosto_av_worst_ms gauge\nrosto_av_worst_ms %.1f\n",
                  avWorstMs);
    out += line;
    out +=
        "# HELP rosto_host_calls_total Calls to the terminal's host, by service and outcome.\n"
        "# TYPE rosto_host_calls_total counter\n";
    for (const auto& [key, c] : calls) {
        std::snprintf(line, sizeof line,
                      "rosto_host_calls_total{service=\"%s\",outcome=\"%s\"} %ld\n",
                      key.first.c_str(), key.second.c_str(), c.count);
        out += line;
    }
    out +=
        "# HELP rosto_host_call_seconds_total Time the host took, by service and outcome.\n"
        "# TYPE rosto_host_call_seconds_total counter\n";
    for (const auto& [key, c] : calls) {
        std::snprintf(line, sizeof line,
                      "rosto_host_call_seconds_total{service=\"%s\",outcome=\"%s\"} %.3f\n",
                      key.first.c_str(), key.second.c_str(), c.seconds);
        out += line;
    }
    return out;
}

bool writeAtomically(const std::filesystem::path& file, const std::string& text) {
    const std::filesystem::path temporary =
        file.parent_path() / ("." + file.filename().string() + "." + std::to_string(::getpid()));
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            return false;
        }
    }
    std::error_code e;
    std::filesystem::rename(temporary, file, e);
    if (e) {
        std::filesystem::remove(temporary, e);
        return false;
    }
    return true;
}

}  // namespace rosto::kiosk
