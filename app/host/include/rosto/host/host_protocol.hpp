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

// The call's id: one for the call, its retry and its cancel ("<session>-<call>"), unique for
// the terminal (a host keys its idempotency by terminal and id).
std::string callIdOf(const dialogue::HostRequest& request, const Caller& caller);

// In secret memory: the slots' values are in it.
dialogue::SecretString requestJson(const dialogue::HostRequest& request, const Caller& caller);
// POST {base}/v1/calls/{service}/cancel: the call given up, named as it was sent; no slots.
std::string cancelJson(const dialogue::HostRequest& request, const Caller& caller,
                       dialogue::CancelReason reason);

// A request as the host reads it, checked against request.schema.json in full (a reference
// host is strict); nullopt with `problem` naming the field when the body is not one.
struct ReceivedRequest {
    dialogue::HostRequest request;
    Caller caller;
    std::string id;
};
std::optional<ReceivedRequest> requestFromJson(const std::string& body, std::string& problem);
// A cancel as the host reads it (cancel.schema.json): the call it names, and why.
struct ReceivedCancel {
    std::uint64_t call = 0;
    std::string id;
    std::string service;
    Caller caller;
    std::string reason;
};
std::optional<ReceivedCancel> cancelFromJson(const std::string& body, std::string& problem);

std::string answerJson(const dialogue::HostAnswer& answer);
// The host's answer, checked (names, sizes, counts, types); an error answer saying what is
// wrong with it otherwise.
dialogue::HostAnswer answerFromJson(const std::string& body);

}  // namespace rosto::host
