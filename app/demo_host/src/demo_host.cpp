#include "rosto/demo_host/demo_host.hpp"

#include <httplib.h>

#include <atomic>
#include <chrono>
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

struct DemoHost::Impl {
    const dialogue::Script& script;
    DemoHostOptions options;
    core::JournalSink log;
    std::unique_ptr<httplib::Server> server;
    std::mutex mutex;  // the demo answers are taken in turn, whichever thread asks
    dialogue::DemoAnswers answers;
    std::atomic<int> count{0};
    std::atomic<bool> stopping{false};

    Impl(const dialogue::Script& s, const DemoHostOptions& o, core::JournalSink l)
        : script(s), options(o), log(std::move(l)), server(serverFor(o)), answers(s) {}

    void answer(const httplib::Request& req, httplib::Response& res) {
        const std::string service = req.matches[1];
        std::string problem;
        const auto received = host::requestFromJson(req.body, problem);
        if (!received || received->request.service != service) {
            res.status = 400;
            res.set_content(
                host::answerJson(dialogue::hostError(
                    received ? "the service in the path and in the body differ" : problem)),
                "application/json");
            return;
        }
        std::pair<dialogue::HostAnswer, core::Seconds> chosen;
        {
            std::lock_guard<std::mutex> lock(mutex);
            chosen = answers.answerFor(service, received->request.sent);
        }
        // a device's event comes after its delay, within the call's own time (a long poll)
        const auto until = std::chrono::steady_clock::now() + chosen.second * options.delayScale;
        while (std::chrono::steady_clock::now() < until && !stopping) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        ++count;
        if (log) {
            log("demo-host: " + service + " for terminal " + received->caller.terminal + " → " +
                chosen.first.outcome);
        }
        res.set_content(host::answerJson(chosen.first), "application/json");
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
