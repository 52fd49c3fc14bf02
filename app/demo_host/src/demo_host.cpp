#include "rosto/demo_host/demo_host.hpp"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "rosto/core/error.hpp"
#include "rosto/dialogue/host.hpp"
#include "rosto/host/host_protocol.hpp"

namespace rosto::demo_host {

namespace {

std::unique_ptr<httplib::Server> serverFor(const DemoHostOptions& o) {
    if (o.cert.empty()) {
        return std::make_unique<httplib::Server>();
    }
    auto tls = std::make_unique<httplib::SSLServer>(
        o.cert.c_str(), o.key.c_str(), o.clientCa.empty() ? nullptr : o.clientCa.c_str());
    if (!tls->is_valid()) {
        throw core::InputError(
            "demo-host: cannot load the certificate " + o.cert.string() + " with its key " +
            o.key.string() +
            (o.clientCa.empty() ? "" : " and the client CA " + o.clientCa.string()));
    }
    return tls;
}

}  // namespace

// What the host remembers of a call, by terminal and id: a retry is answered as the call was,
// and a cancel after the answer is too late (the host had acted).
struct CallRecord {
    bool answered = false;
    bool cancelled = false;
    dialogue::HostAnswer answer;
};
constexpr size_t kRememberedCalls = 10000;

struct DemoHost::Impl {
    const dialogue::Script& script;
    DemoHostOptions options;
    core::JournalSink log;
    std::unique_ptr<httplib::Server> server;
    std::mutex mutex;  // the demo answers are taken in turn, whichever thread asks
    dialogue::DemoAnswers answers;
    std::map<std::string, CallRecord> calls;  // by "terminal id"
    std::deque<std::string> callOrder;        // the oldest forgotten first
    std::atomic<int> count{0};
    std::atomic<bool> stopping{false};

    Impl(const dialogue::Script& s, const DemoHostOptions& o, core::JournalSink l)
        : script(s), options(o), log(std::move(l)), server(serverFor(o)), answers(s) {}

    void refuse(httplib::Response& res, int status, const std::string& problem) {
        res.status = status;
        res.set_content(host::answerJson(dialogue::hostError(problem)), "application/json");
        if (log) {
            log("demo-host: refused (" + std::to_string(status) + "): " + problem);
        }
    }

    // The request's body, when it is JSON as the contract says.
    bool isJson(const httplib::Request& req, httplib::Response& res) {
        const std::string type = req.get_header_value("Content-Type");
        if (type.rfind("application/json", 0) != 0) {
            refuse(res, 415, "Content-Type is '" + type.substr(0, 60) + "', not application/json");
            return false;
        }
        return true;
    }

    CallRecord& recordOf(const std::string& key) {
        if (!calls.count(key)) {
            if (callOrder.size() >= kRememberedCalls) {
                calls.erase(callOrder.front());
                callOrder.pop_front();
            }
            callOrder.push_back(key);
        }
        return calls[key];
    }

    void answer(const httplib::Request& req, httplib::Response& res) {
        const std::string service = req.matches[1];
        std::string problem;
        if (!isJson(req, res)) {
            return;
        }
        const auto received = host::requestFromJson(req.body, problem);
        if (!received || received->request.service != service) {
            return refuse(res, 400,
                          received ? "the service in the path and in the body differ" : problem);
        }
        const std::string key = received->caller.terminal + " " + received->id;
        std::pair<dialogue::HostAnswer, core::Seconds> chosen;
        bool again = false;
        {
            std::lock_guard<std::mutex> lock(mutex);
            const auto known = calls.find(key);
            again = known != calls.end() && known->second.answered;
            chosen = again ? std::pair(known->second.answer, core::Seconds(0))
                           : answers.answerFor(service, received->request.sent);
        }
        // a device's event comes after its delay, within the call's own time (a long poll)
        const auto until = std::chrono::steady_clock::now() + chosen.second * options.delayScale;
        bool cancelled = false;
        while (std::chrono::steady_clock::now() < until && !stopping && !cancelled) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            std::lock_guard<std::mutex> lock(mutex);
            const auto known = calls.find(key);
            cancelled = known != calls.end() && known->second.cancelled;
        }
        {
            std::lock_guard<std::mutex> lock(mutex);
            CallRecord& record = recordOf(key);
            cancelled = record.cancelled;
            if (!cancelled) {
                record.answered = true;
                record.answer = chosen.first;
            }
        }
        ++count;
        if (cancelled) {  // its one journal line is the refusal's
            return refuse(res, 409,
                          service + " call " + received->id + " for terminal " +
                              received->caller.terminal + " was cancelled: not done");
        }
        if (log) {
            log("demo-host: " + service + " call " + received->id + " for terminal " +
                received->caller.terminal + " → " + chosen.first.outcome +
                (again ? " (a retry: answered as before)" : ""));
        }
        res.set_content(host::answerJson(chosen.first), "application/json");
    }

    // A cancel: the call not yet answered is not done (its long poll ends); one answered
    // already is too late, and what it did stands.
    void cancel(const httplib::Request& req, httplib::Response& res) {
        const std::string service = req.matches[1];
        std::string problem;
        if (!isJson(req, res)) {
            return;
        }
        const auto received = host::cancelFromJson(req.body, problem);
        if (!received || received->service != service) {
            return refuse(res, 400,
                          received ? "the service in the path and in the body differ" : problem);
        }
        dialogue::HostAnswer a;
        {
            std::lock_guard<std::mutex> lock(mutex);
            CallRecord& record = recordOf(received->caller.terminal + " " + received->id);
            a.outcome = record.answered ? "too_late" : "cancelled";
            record.cancelled = !record.answered;
        }
        if (log) {
            log("demo-host: cancel of " + service + " call " + received->id + " for terminal " +
                received->caller.terminal + " (" + received->reason + ") → " + a.outcome);
        }
        res.set_content(host::answerJson(a), "application/json");
    }
};

DemoHost::DemoHost(const dialogue::Script& script, const DemoHostOptions& options,
                   core::JournalSink log)
    : impl_(std::make_unique<Impl>(script, options, std::move(log))) {
    Impl& i = *impl_;
    i.server->set_payload_max_length(host::kMaxResponseBytes);
    i.server->set_read_timeout(10, 0);
    i.server->Post(
        R"(/v1/calls/([a-z0-9_]{1,64}))",
        [&i](const httplib::Request& req, httplib::Response& res) { i.answer(req, res); });
    i.server->Post(
        R"(/v1/calls/([a-z0-9_]{1,64})/cancel)",
        [&i](const httplib::Request& req, httplib::Response& res) { i.cancel(req, res); });
    i.server->Get("/v1/health", [](const httplib::Request&, httplib::Response& res) {
        res.set_content("{\"status\":\"ok\"}", "application/json");
    });
}

DemoHost::~DemoHost() {
    stop();
}

int DemoHost::bind() {
    Impl& i = *impl_;
    const int port =
        i.options.port == 0
            ? i.server->bind_to_any_port(i.options.address.c_str())
            : (i.server->bind_to_port(i.options.address.c_str(), i.options.port) ? i.options.port
                                                                                 : -1);
    if (port <= 0) {
        throw core::InputError("demo-host: cannot listen on " + i.options.address + ":" +
                               std::to_string(i.options.port));
    }
    return port;
}

void DemoHost::serve() {
    impl_->server->listen_after_bind();
}

void DemoHost::stop() {
    impl_->stopping = true;
    impl_->server->stop();
}

int DemoHost::answered() const {
    return impl_->count;
}

}  // namespace rosto::demo_host
