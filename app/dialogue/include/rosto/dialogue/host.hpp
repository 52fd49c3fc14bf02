#pragma once

// The terminal's own systems as the dialogue sees them: a call (or a wait for a device) is
// started, then looked at once a frame until it has its answer; nothing here waits. The kiosk
// gives the engine's requests to a Host (HTTP in app/host, or the script's demo data) and the
// answers back to the engine. The contract on the wire is docs/host-api.md.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rosto/dialogue/script.hpp"
#include "rosto/dialogue/secret.hpp"

namespace rosto::dialogue {

struct HostRequest {
    std::uint64_t id = 0;       // the engine's own count: an answer to an older call is dropped
    std::uint64_t session = 0;  // the customer's, counted by the engine from 1
    // names this call, its retry and its cancel to the host across runs and terminals: set by
    // the Host that sends it (docs/host-api.md's "id")
    std::string key;
    Call::Kind kind = Call::Kind::Call;
    std::string service;
    SecretSlots sent;         // the slots the script sends, by name
    bool secret = false;      // one of them is a secret slot: TLS, a Unix socket or loopback only
    bool idempotent = false;  // a retry is safe
    core::Seconds timeout{8};
};

using HostList = std::vector<SecretSlots>;

struct HostAnswer {
    // "ok", or what the host names ("nao_encontrado"), or "error" (the host's own); or how the
    // call failed without the host naming an outcome: "timeout", "unreachable", "invalid"
    std::string outcome = "ok";
    SecretSlots values;
    std::map<std::string, HostList> lists;
    std::string problem;  // with a failure: what went wrong, for the log (no customer data)
};

// An answer that is a failure of kind `outcome` (kOutcomeError by default: the host said so).
HostAnswer hostError(std::string problem, const char* outcome = kOutcomeError);
// The host could not be asked: no connection, nothing done.
inline HostAnswer hostUnreachable(std::string problem) {
    return hostError(std::move(problem), kOutcomeUnreachable);
}
// The host answered what breaks the contract: what it did is not known.
inline HostAnswer hostInvalid(std::string problem) {
    return hostError(std::move(problem), kOutcomeInvalid);
}
// An outcome no host names: the kiosk's own account of how a call ended.
bool isFailure(const std::string& outcome);

class PendingCall {
  public:
    virtual ~PendingCall() = default;
    // The answer once it is there (given once), nothing yet otherwise. Never blocks.
    virtual std::optional<HostAnswer> poll() = 0;
    // The customer gave up, or the engine's time ran out: drop what the host may still answer.
    virtual void cancel() = 0;
    // When the answer will be there, on the clock the host was given, if the host knows (the
    // demo data does; a host across a network does not): a runner on a clock of its own jumps
    // to it instead of waiting.
    virtual std::optional<core::Seconds> due() const { return std::nullopt; }
};

// Why a call was given up, as the host is told.
enum class CancelReason { Customer, Timeout };
const char* reasonName(CancelReason reason);  // "customer", "timeout"

class Host {
  public:
    virtual ~Host() = default;
    virtual std::unique_ptr<PendingCall> start(const HostRequest& request) = 0;
    // Tells the host a call it was given is given up (the customer's Cancelar, the kiosk's
    // time): its answer (`cancelled`, or `too_late` when it had already acted) is for the log.
    virtual std::unique_ptr<PendingCall> cancel(const HostRequest& request,
                                                CancelReason reason) = 0;
};

// The answers of the script's demo data (`services:` in its data file): what a pass of the demo
// meets, every outcome in turn. `answerFor` picks the answer and counts the turn; it is what
// `rosto demo-host` answers over HTTP too.
class DemoAnswers {
  public:
    explicit DemoAnswers(const Script& script) : script_(script) {}
    // The answer and the delay before it (a device's event), or an error answer naming a
    // service the data does not have.
    std::pair<HostAnswer, core::Seconds> answerFor(const std::string& service,
                                                   const SecretSlots& sent);

  private:
    const Script& script_;
    std::map<std::string, size_t> turns_;
};

// A Host that answers from the demo data, after each answer's delay on `clock`: the one way
// demo data reach the engine, on the kiosk's clock and on a text session's own.
class DataHost : public Host {
  public:
    DataHost(const Script& script, core::Clock clock);
    std::unique_ptr<PendingCall> start(const HostRequest& request) override;
    // The demo data cancels at once: `cancelled`.
    std::unique_ptr<PendingCall> cancel(const HostRequest& request, CancelReason reason) override;

  private:
    DemoAnswers answers_;
    core::Clock clock_;
};

}  // namespace rosto::dialogue
