// `rosto demo-host`: the reference host, answering a script's calls from its demo data.

#include <thread>

#include "commands.hpp"
#include "rosto/core/clock.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/text.hpp"
#include "rosto/demo_host/demo_host.hpp"
#include "rosto/service/systemd.hpp"

namespace rosto::cli {

namespace {

struct DemoHostCommandOptions {
    std::string script;
    std::string listen = "127.0.0.1:0";
    demo_host::DemoHostOptions host;
    double runForS = 0;
};

void runDemoHost(DemoHostCommandOptions& o, const Io& io) {
    const size_t colon = o.listen.rfind(':');
    if (colon == std::string::npos || colon == 0) {
        throw core::InputError("demo-host: --listen expects ADDRESS:PORT, found '" + o.listen +
                               "'");
    }
    o.host.address = o.listen.substr(0, colon);
    try {
        o.host.port = std::stoi(o.listen.substr(colon + 1));
    } catch (const std::exception&) {
        o.host.port = -1;
    }
    if (o.host.port < 0 || o.host.port > 65535) {
        throw core::InputError("demo-host: --listen: the port must be 0 to 65535");
    }
    const auto script = loadScriptReporting(o.script, io.err);
    if (!script) {
        throw core::InputError(o.script + ": the script has errors; the host does not start");
    }
    // each call answered is a routine record, not a warning
    demo_host::DemoHost host(*script, o.host, [&io](const std::string& record) {
        io.err << "rosto: " << core::text::oneLine(record, 1000) << std::endl;
    });
    const int port = host.bind();
    io.out << "demo-host: answering " << script->demoAnswers.size() << " services of " << o.script
           << " on " << (o.host.cert.empty() ? "http" : "https") << "://" << o.host.address << ":"
           << port << std::endl;
    service::stopOnTerminationSignals();
    std::thread server([&host] { host.serve(); });
    const core::Seconds started = core::steadySeconds();
    while (!service::stopRequested() &&
           (o.runForS <= 0 || core::steadySeconds() - started < core::Seconds(o.runForS))) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    host.stop();
    server.join();
    io.out << "demo-host: " << host.answered() << " calls answered" << std::endl;
}

}  // namespace

void addDemoHostCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<DemoHostCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "demo-host", "the reference host: answer a script's calls from its demo data over HTTP");
    command->footer(
        "POST /v1/calls/SERVICE with the request of docs/host-api.md; the answers of the "
        "script's data file (services:) in turn, a device's event after its delay_s. The "
        "kiosk talks to it with --host http://ADDRESS:PORT. Stops on SIGTERM or Ctrl+C.");
    command->add_option("--script", o->script, "the dialogue script whose demo data answers")
        ->type_name("FILE")
        ->required();
    command->add_option("--listen", o->listen, "where to listen (port 0: any free one, printed)")
        ->type_name("ADDRESS:PORT");
    command->add_option("--cert", o->host.cert, "serve https with this certificate (PEM)")
        ->type_name("FILE");
    command->add_option("--key", o->host.key, "… and its private key")->type_name("FILE");
    command
        ->add_option("--client-ca", o->host.clientCa,
                     "serve only terminals whose certificate this CA signed (mutual TLS)")
        ->type_name("FILE");
    command
        ->add_option("--delay-scale", o->host.delayScale,
                     "the data's delays times this (0: at once)")
        ->check(CLI::Range(0.0, 10.0));
    command->add_option("--run-for", o->runForS, "stop after this many seconds")
        ->type_name("S")
        ->check(CLI::Range(0.0, 7 * 24 * 3600.0));
    command->callback([o, &io] {
        if (o->host.cert.empty() != o->host.key.empty()) {
            throw core::InputError("demo-host: --cert and --key go together");
        }
        runDemoHost(*o, io);
    });
}

}  // namespace rosto::cli
