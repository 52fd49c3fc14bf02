#pragma once

// A dialogue driven by lines of text, as `rosto dialogue` reads them and as tests replay them:
// an option's key, typed digits or text, "timeout" (nobody answers until the next timeout),
// "stop" (a touch while the attendant speaks), "repetir", "cancelar". The session keeps its own
// clock (two seconds per action, timeouts to the second), so a replay is exact. A script's calls
// are answered by a Host given to it, waited for (a line-by-line runner has nothing else to do
// meanwhile), or by the script's demo data on the session's own clock, which jumps to each
// answer's delay instead of waiting for it.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/host.hpp"

namespace rosto::dialogue {

class Session {
  public:
    // `host`, when given, must outlive the session.
    Session(const Script& script, const Wording& wording, std::function<int()> localHour,
            Host* host = nullptr);

    // The customer arrives: the first reply.
    const Reply& begin();
    // One line; nullopt when nothing changes (a timeout on the welcome screen; a digit but 0 on
    // the hand-off screen, which keeps the customer there as the kiosk does). On the welcome
    // screen — after a goodbye too — any line is the next customer's touch.
    std::optional<Reply> act(const std::string& line);

    const Reply& last() const { return last_; }
    // Every reply of the last begin() or act(), in order: a call's reply, then its answer's.
    const std::vector<Reply>& steps() const { return steps_; }
    const Engine& engine() const { return engine_; }
    core::Seconds now() const { return now_; }

  private:
    const Reply& settle(Reply r);
    // The host's answer to `request`, waited for up to its timeout; nothing after it (the
    // session's clock is then at the call's deadline).
    std::optional<HostAnswer> waitForTheHost(const HostRequest& request);

    Engine engine_;
    std::unique_ptr<Host> demoData_;  // when no host is given
    Host* host_;
    Reply last_;
    std::vector<Reply> steps_;
    core::Seconds now_{0};
};

}  // namespace rosto::dialogue
