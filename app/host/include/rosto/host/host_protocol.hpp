#pragma once

// The messages between a terminal and its host as JSON (docs/host-api.md, and the schemas in
// config/host/): written and read here with nlohmann-json, which no other library links. The
// kiosk's HTTP client and `rosto demo-host` both speak through these.

#include <cstdint>
#include <optional>
#include <string>

#include "rosto/dialogue/host.hpp"

namespace rosto::host {

inline constexpr int kProtocolVersion = 1;
// What a host may answer: more is refused, not read.
inline constexpr size_t kMaxResponseBytes = size_t{1} << 20;

// Who asks: the terminal's name in kiosk.conf and the customer's session (a number the kiosk
// gives each customer, with its own start time, so that no two terminals' or runs' collide).
struct Caller {
    std::string terminal;
    std::string session;
};

// In secret memory: the slots' values are in it.
dialogue::SecretString requestJson(const dialogue::HostRequest& request, const Caller& caller);

// A request as the host reads it; nullopt with `problem` set when the body is not one.
struct ReceivedRequest {
    dialogue::HostRequest request;
    Caller caller;
};
std::optional<ReceivedRequest> requestFromJson(const std::string& body, std::string& problem);

std::string answerJson(const dialogue::HostAnswer& answer);
// The host's answer, checked (names, sizes, counts, types); an error answer saying what is
// wrong with it otherwise.
dialogue::HostAnswer answerFromJson(const std::string& body);

}  // namespace rosto::host
