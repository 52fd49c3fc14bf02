// `rosto host-check --script FILE URL`: the host team's conformance test. Each call the script
// makes is sent to the host with the demo data's slot values, once per demo answer the data
// has for it (a reference host answers them in turn), and each answer is checked as the kiosk
// would: the schema, what the node receives, what its sentences can write, a way for its
// outcome. One line per answer; the status says whether every one fits.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "commands.hpp"
#include "rosto/core/error.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/wording.hpp"
#include "rosto/host/http_host.hpp"

namespace rosto::cli {

namespace {

struct HostCheckOptions {
    std::string script;
    std::string url;
    host::HostConfig host;
};

// The value a demo pass would send for `slot`: the demo answer's `when`, the data file's value,
// what the demo customer types, or what an option sets.
std::optional<std::string> sampleOf(const dialogue::Script& s, const std::string& slot,
                                    const dialogue::DemoAnswer* answer) {
    if (answer != nullptr) {
        if (const auto w = answer->when.find(slot); w != answer->when.end()) {
            return w->second;
        }
    }
    if (const auto d = s.data.find(slot); d != s.data.end()) {
        return d->second;
    }
    for (const auto& n : s.nodes) {
        if (n.ask && n.ask->slot == slot) {
            return dialogue::demoValueOf(*n.ask);
        }
    }
    for (const auto& n : s.nodes) {
        for (const auto& o : n.options) {
            if (const auto v = o.set.find(slot); v != o.set.end()) {
                return v->second;
            }
        }
    }
    // a value an earlier call received (the card's number the reader gave): as its demo gives it
    for (const auto& [service, answers] : s.demoAnswers) {
        for (const auto& a : answers) {
            if (const auto v = a.values.find(slot); v != a.values.end()) {
                return v->second;
            }
        }
    }
    return std::nullopt;
}

// The host answered, and within the contract: its own error is an answer the script has a way
// for (its own, or the attendant's); what the kiosk would call timeout, unreachable or invalid
// is the host's fault.
bool breaks(const dialogue::HostAnswer& a, const std::string& problem) {
    return !problem.empty() && a.outcome != dialogue::kOutcomeError;
}

std::optional<dialogue::HostAnswer> awaited(dialogue::PendingCall& call, core::Seconds within) {
    const auto end =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(within.count() + 2);
    while (std::chrono::steady_clock::now() < end) {
        if (auto a = call.poll()) {
            return a;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
}

void runHostCheck(HostCheckOptions& o, const Io& io) {
    const auto script = loadScriptReporting(o.script, io.err);
    if (!script) {
        throw core::InputError(o.script + ": the script has errors; nothing is sent");
    }
    o.host.url = o.url;
    if (o.host.terminal.empty()) {
        o.host.terminal = "host-check";
    }
    const auto host = host::makeHttpHost(
        o.host, [&io](const std::string& w) { io.err << "rosto: warning: " << w << std::endl; });
    static const dialogue::Wording kNoWords;
    const dialogue::Engine engine(*script, kNoWords, [] { return 9; });
    size_t answers = 0;
    size_t broken = 0;
    std::uint64_t id = 0;
    for (const auto& n : script->nodes) {
        if (!n.call) {
            continue;
        }
        const dialogue::Call& c = *n.call;
        const auto demo = script->demoAnswers.find(c.service);
        const size_t turns = demo == script->demoAnswers.end() ? 1 : demo->second.size();
        for (size_t turn = 0; turn < turns; ++turn) {
            const dialogue::DemoAnswer* given =
                demo == script->demoAnswers.end() ? nullptr : &demo->second[turn];
            dialogue::SecretSlots samples;
            std::string missing;
            for (const auto& slot : c.send) {
                if (const auto v = sampleOf(*script, slot, given)) {
                    samples[slot] = dialogue::toSecret(*v);
                } else {
                    missing += (missing.empty() ? "" : ", ") + slot;
                }
            }
            // as the kiosk's engine makes it: money as "30.00", a secret known as one
            dialogue::HostRequest request = engine.requestOf(n, samples);
            request.id = ++id;
            request.session = 1;
            const auto started = std::chrono::steady_clock::now();
            const auto answer = awaited(*host->start(request), c.timeout);
            const double ms = std::chrono::duration<double, std::milli>(
                                  std::chrono::steady_clock::now() - started)
                                  .count();
            const std::string problem =
                answer ? engine.answerProblem(n, *answer) : "no answer within timeout_s";
            const bool broke = !answer || breaks(*answer, problem);
            ++answers;
            broken += broke ? 1 : 0;
            char took[32];
            std::snprintf(took, sizeof took, "%.0f ms", ms);
            const auto onWay = answer ? n.on.find(answer->outcome) : n.on.end();
            const std::string way = broke                 ? ""
                                    : onWay != n.on.end() ? " → " + onWay->second
                                    : answer->outcome == dialogue::kOutcomeOk ? " → " + n.next
                                                                              : " → the attendant";
            io.out << (broke ? "BREAK " : "ok    ") << c.service << " (node " << n.name
                   << ", answer " << turn + 1 << " of " << turns
                   << "): " << (answer ? answer->outcome : std::string("none")) << way << " in "
                   << took << (problem.empty() || !broke ? "" : ": " + problem)
                   << (missing.empty() ? "" : " [no demo value for " + missing + "]") << "\n";
        }
    }
    io.out << "host-check: " << answers << " answers from " << o.url << ": "
           << (broken == 0 ? "every one fits " + o.script
                           : std::to_string(broken) + " break the contract of " + o.script)
           << std::endl;
    if (broken > 0) {  // status 1: the host is at fault, not the input
        throw std::runtime_error("host-check: " + std::to_string(broken) + " of " +
                                 std::to_string(answers) + " answers break the contract");
    }
}

}  // namespace

void addHostCheckCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<HostCheckOptions>();
    CLI::App* command = app.add_subcommand(
        "host-check", "check a host against a script: each call sent, each answer checked");
    command->footer(
        "Sends each call the script makes (its demo data's slot values, once per demo answer of "
        "the service) to the host at URL, and checks each answer against the host API's schema "
        "and against the ways the script has for it. A line per answer; exit status 1 when one "
        "breaks the contract. Point it at the host a terminal will use, before the terminal.");
    command->add_option("--script", o->script, "the dialogue script whose calls are sent")
        ->type_name("FILE")
        ->required();
    command->add_option("url", o->url, "the host: https://…, http://127.0.0.1:PORT or unix:/path")
        ->required();
    command->add_option("--ca", o->host.caFile, "https: the CA that signed the host's certificate")
        ->type_name("FILE");
    command->add_option("--cert", o->host.certFile, "https: this terminal's certificate")
        ->type_name("FILE");
    command->add_option("--key", o->host.keyFile, "… and its key")->type_name("FILE");
    command->add_option("--terminal", o->host.terminal, "the terminal's name sent (host-check)");
    command->callback([o, &io] { runHostCheck(*o, io); });
}

}  // namespace rosto::cli
