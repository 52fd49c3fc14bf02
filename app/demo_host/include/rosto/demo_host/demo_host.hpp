#pragma once

// The reference host (`rosto demo-host`): it answers every service of a script from the
// script's demo data over the wire protocol of docs/host-api.md, a device's event after the
// answer's delay. What the tests talk to, what an integrator reads as the example, and what a
// demo terminal can be pointed at. cpp-httplib is linked here and nowhere else.

#include <filesystem>
#include <memory>
#include <string>

#include "rosto/core/log.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::demo_host {

struct DemoHostOptions {
    std::string address = "127.0.0.1";
    int port = 0;  // 0: any free port (printed)
    // TLS: the host's certificate and key; with clientCa, only terminals with a certificate it
    // signed are served (mutual TLS, as bank networks run)
    std::filesystem::path cert, key, clientCa;
    double delayScale = 1;  // the demo data's delays times this (0 in a quick test)
};

class DemoHost {
  public:
    // InputError for a TLS certificate or key that cannot be loaded.
    DemoHost(const dialogue::Script& script, const DemoHostOptions& options, core::JournalSink log);
    ~DemoHost();
    DemoHost(const DemoHost&) = delete;
    DemoHost& operator=(const DemoHost&) = delete;

    // Binds; the port it listens on. InputError when it cannot.
    int bind();
    // Serves until stop() (from another thread, or a signal handler's flag).
    void serve();
    void stop();
    // Calls answered so far.
    int answered() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rosto::demo_host
