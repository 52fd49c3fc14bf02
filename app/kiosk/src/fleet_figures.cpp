#include "fleet_figures.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <system_error>

namespace rosto::kiosk {

namespace {

std::string decimals(double value, int places) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", places, value);
    return text;
}

void header(std::string& out, const char* name, const char* help, const char* type) {
    out += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
}

void counter(std::string& out, const char* name, const char* help, long value) {
    header(out, name, help, "counter");
    out += std::string(name) + " " + std::to_string(value) + "\n";
}

// One counter per service and outcome; `value` writes a figure of the calls.
template <typename Value>
void perCall(std::string& out, const char* name, const char* help,
             const std::map<std::pair<std::string, std::string>, FleetFigures::Calls>& calls,
             Value value) {
    header(out, name, help, "counter");
    for (const auto& [key, c] : calls) {
        out += std::string(name) + "{service=\"" + key.first + "\",outcome=\"" + key.second +
               "\"} " + value(c) + "\n";
    }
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
    header(out, "rosto_av_worst_ms", "The worst distance of sound and mouth since start.", "gauge");
    out += "rosto_av_worst_ms " + decimals(avWorstMs, 1) + "\n";
    perCall(out, "rosto_host_calls_total", "Calls to the terminal's host, by service and outcome.",
            calls, [](const Calls& c) { return std::to_string(c.count); });
    perCall(out, "rosto_host_call_seconds_total", "Time the host took, by service and outcome.",
            calls, [](const Calls& c) { return decimals(c.seconds, 3); });
    return out;
}

bool writeAtomically(const std::filesystem::path& file, const std::string& text) {
    const std::filesystem::path temporary =
        file.parent_path() / ("." + file.filename().string() + "." + std::to_string(::getpid()));
    // 0644 whatever the kiosk's umask (0077): node_exporter reads it as another user, and no
    // customer's data is in it
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        return false;
    }
    bool written = ::fchmod(fd, 0644) == 0;
    for (size_t done = 0; written && done < text.size();) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        written = n > 0;
        done += written ? static_cast<size_t>(n) : 0;
    }
    written = ::close(fd) == 0 && written;
    std::error_code e;
    if (written) {
        std::filesystem::rename(temporary, file, e);
    }
    if (!written || e) {
        std::filesystem::remove(temporary, e);
        return false;
    }
    return true;
}

}  // namespace rosto::kiosk
