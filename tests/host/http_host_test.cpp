// The HTTP client against real servers: the reference host over loopback and over TLS with
// client certificates, a Unix domain socket, and servers that misbehave (too large, too slow,
// a wrong status, a redirect). No fake of libcurl.

#include "rosto/host/http_host.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "dialogue/dialogue_support.hpp"
#include "rosto/core/error.hpp"
#include "rosto/demo_host/demo_host.hpp"
#include "support/json_schema.hpp"
#include "support/temp_dir.hpp"

namespace rosto::host {
namespace {

using ::testing::HasSubstr;

const char* kScript = R"(
start: inicio
data: dados.yaml
nodes:
  inicio:
    say: "Olá"
    call: { service: saldo, send: [conta], receive: [saldo] }
    next: fim
  fim:
    say: "Tchau {saldo:money}"
    end: true
)";
const char* kData = R"(
services:
  saldo:
    - { outcome: ok, values: { saldo: "1234.56" } }
  lento:
    - { outcome: ok, delay_s: 5 }
)";

// The answer of `call`, waiting for it as the kiosk's frames would (at most `seconds`).
std::optional<dialogue::HostAnswer> await(dialogue::PendingCall& call, double seconds = 10) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (auto a = call.poll()) {
            return a;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
}

dialogue::HostRequest request(const std::string& service, bool secret = false) {
    dialogue::HostRequest r;
    r.id = 1;
    r.session = 1;
    r.service = service;
    r.sent["conta"] = dialogue::toSecret("123456");
    r.secret = secret;
    r.timeoutS = 3;
    return r;
}

// The reference host on a free loopback port, served on a thread of its own.
struct RunningDemoHost {
    test::ScriptFixture fixture{kScript, kData};
    demo_host::DemoHost host;
    int port;
    std::thread thread;
    explicit RunningDemoHost(demo_host::DemoHostOptions o = {})
        : host(fixture.script(), o, {}), port(host.bind()), thread([this] { host.serve(); }) {}
    ~RunningDemoHost() {
        host.stop();
        thread.join();
    }
};

TEST(HttpHost, AsksTheReferenceHostOverLoopbackWithASecret) {
    RunningDemoHost demo;
    HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(demo.port);
    c.terminal = "atm-03";
    const auto host = makeHttpHost(c, {});
    const auto call = host->start(request("saldo", true));
    const auto a = await(*call);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "ok") << a->problem;
    EXPECT_EQ(dialogue::fromSecret(a->values.at("saldo")), "1234.56");
    EXPECT_EQ(demo.host.answered(), 1);
}

TEST(HttpHost, ASecretIsNotSentOverPlainHttpToAnotherMachine) {
    const Endpoint e = endpointOf("http://192.0.2.10:8080/rosto", "host");
    EXPECT_FALSE(mayCarrySecrets(e));
    EXPECT_TRUE(mayCarrySecrets(endpointOf("http://127.0.0.1:8080", "host")));
    EXPECT_TRUE(mayCarrySecrets(endpointOf("https://banco.exemplo/rosto", "host")));
    EXPECT_TRUE(mayCarrySecrets(endpointOf("unix:/run/terminal.sock", "host")));
    HostConfig c;
    c.url = "http://192.0.2.10:8080/rosto";  // TEST-NET-1: nothing answers there
    const auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)), 2);
    ASSERT_TRUE(a) << "refused at once, without trying the network";
    EXPECT_THAT(a->problem, HasSubstr("a secret slot is sent only over https"));
}

TEST(HttpHost, AConfigurationThatCannotWorkIsRefusedWithItsKey) {
    const auto refused = [](HostConfig c) {
        try {
            makeHttpHost(c, {});
        } catch (const core::InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    HostConfig c;
    c.url = "ftp://x";
    EXPECT_THAT(refused(c), HasSubstr("expected an https:// URL"));
    c.url = "https://banco.exemplo";
    EXPECT_THAT(refused(c), HasSubstr("host_ca: an https host needs the CA file"));
    c.caFile = "/nonexistent/ca.pem";
    EXPECT_THAT(refused(c), HasSubstr("host_ca: cannot read"));
    c.url = "unix:relative.sock";
    EXPECT_THAT(refused(c), HasSubstr("expected unix:/path/to/socket"));
}

TEST(HttpHost, ACallThatOutlivesItsTimeIsAnErrorAndACancelledOneAnswersNothing) {
    RunningDemoHost demo;
    HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(demo.port);
    const auto host = makeHttpHost(c, {});
    dialogue::HostRequest slow = request("lento");
    slow.timeoutS = 0.5;
    const auto late = await(*host->start(slow), 5);
    ASSERT_TRUE(late);
    EXPECT_THAT(late->problem, HasSubstr("could not be asked"));
    const auto cancelled = host->start(request("lento"));
    cancelled->cancel();
    EXPECT_FALSE(await(*cancelled, 1.5)) << "nothing after cancel";
}

TEST(HttpHost, ARefusedConnectionIsAnError) {
    HostConfig c;
    c.url = "http://127.0.0.1:1";  // nothing listens on port 1
    const auto a = await(*makeHttpHost(c, {})->start(request("saldo")));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "error");
    EXPECT_THAT(a->problem, HasSubstr("could not be asked"));
}

// A server on a Unix domain socket that answers each connection with `response` (the status
// line, headers and body as bytes) and keeps the last request it read.
struct UnixServer {
    test::TempDir dir;
    std::string path = (dir.path() / "terminal.sock").string();
    std::string response;
    std::string lastRequest;
    int fd = -1;
    std::thread thread;
    std::atomic<bool> stopping{false};

    explicit UnixServer(std::string answer) : response(std::move(answer)) {
        fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        path.copy(address.sun_path, sizeof address.sun_path - 1);
        EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        EXPECT_EQ(::listen(fd, 4), 0);
        thread = std::thread([this] {
            while (!stopping) {
                const int client = ::accept(fd, nullptr, nullptr);
                if (client < 0) {
                    return;
                }
                std::string got;
                char buffer[4096];
                // the headers, then the body of Content-Length bytes
                while (true) {
                    const ssize_t n = ::read(client, buffer, sizeof buffer);
                    if (n <= 0) {
                        break;
                    }
                    got.append(buffer, static_cast<size_t>(n));
                    const size_t end = got.find("\r\n\r\n");
                    const size_t length = got.find("Content-Length: ");
                    if (end != std::string::npos && length != std::string::npos &&
                        got.size() >= end + 4 + std::stoul(got.substr(length + 16))) {
                        break;
                    }
                }
                lastRequest = got;
                for (size_t sent = 0; sent < response.size();) {
                    const ssize_t n = ::send(client, response.data() + sent, response.size() - sent,
                                             MSG_NOSIGNAL);
                    if (n <= 0) {
                        break;
                    }
                    sent += static_cast<size_t>(n);
                }
                ::close(client);
            }
        });
    }
    ~UnixServer() {
        stopping = true;
        ::shutdown(fd, SHUT_RDWR);
        ::close(fd);
        thread.join();
    }
    static std::string ok(const std::string& body, const std::string& status = "200 OK") {
        return "HTTP/1.1 " + status + "\r\nContent-Type: application/json\r\nContent-Length: " +
               std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
    }
};

TEST(HttpHost, AsksOverAUnixSocketAndSendsWhatTheSchemaSays) {
    UnixServer server(UnixServer::ok(R"({"outcome":"ok","values":{"saldo":"10.00"}})"));
    HostConfig c;
    c.url = "unix:" + server.path;
    c.terminal = "atm-03";
    const auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "ok") << a->problem;
    EXPECT_THAT(server.lastRequest, HasSubstr("POST /v1/calls/saldo HTTP/1.1"));
    const std::string body = server.lastRequest.substr(server.lastRequest.find("\r\n\r\n") + 4);
    EXPECT_EQ(test::schemaProblems("request", body), "");
    EXPECT_THAT(body, HasSubstr(R"("terminal":"atm-03")"));
    EXPECT_EQ(server.lastRequest.substr(0, server.lastRequest.find("\r\n")).find("123456"),
              std::string::npos)
        << "a slot's value is never in the URL";
}

TEST(HttpHost, WhatAServerMayNotAnswerIsAnError) {
    const std::pair<std::string, std::string> cases[] = {
        {UnixServer::ok(R"({"outcome":"ok"})", "503 Service Unavailable"), "HTTP 503"},
        {"HTTP/1.1 302 Found\r\nLocation: http://elsewhere/\r\nContent-Length: 0\r\n\r\n",
         "HTTP 302"},
        {UnixServer::ok("<html>oops</html>"), "not a JSON object"},
        {UnixServer::ok("{\"outcome\":\"ok\",\"values\":{\"x\":\"" + std::string(1200000, 'a') +
                        "\"}}"),
         "larger than 1 MB"},
    };
    for (const auto& [response, why] : cases) {
        UnixServer server(response);
        HostConfig c;
        c.url = "unix:" + server.path;
        const auto a = await(*makeHttpHost(c, {})->start(request("saldo")));
        ASSERT_TRUE(a);
        EXPECT_EQ(a->outcome, "error");
        EXPECT_THAT(a->problem, HasSubstr(why));
    }
}

// A CA, a host certificate for 127.0.0.1 and a terminal's client certificate, made by openssl.
struct Certificates {
    test::TempDir dir;
    std::filesystem::path at(const char* name) const { return dir.path() / name; }
    Certificates() {
        const std::string d = dir.path().string();
        const std::string script =
            "cd '" + d +
            "' && unset LD_PRELOAD && openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key "
            "-out ca.pem -days 2 "
            "-subj /CN=rosto-test-ca 2>/dev/null && "
            "printf 'subjectAltName=IP:127.0.0.1\\n' > san.ext && "
            "openssl req -newkey rsa:2048 -nodes -keyout host.key -out host.csr -subj "
            "/CN=127.0.0.1 2>/dev/null && "
            "openssl x509 -req -in host.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
            "host.pem -days 2 -extfile san.ext 2>/dev/null && "
            "openssl req -newkey rsa:2048 -nodes -keyout terminal.key -out terminal.csr -subj "
            "/CN=atm-03 2>/dev/null && "
            "openssl x509 -req -in terminal.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out "
            "terminal.pem -days 2 2>/dev/null && "
            "openssl req -x509 -newkey rsa:2048 -nodes -keyout other.key -out other.pem -days 2 "
            "-subj /CN=other-ca 2>/dev/null";
        EXPECT_EQ(std::system(script.c_str()), 0) << "openssl could not make the certificates";
    }
};

TEST(HttpHost, MutualTlsServesOnlyATerminalWithACertificateTheHostTrusts) {
    Certificates certs;
    demo_host::DemoHostOptions o;
    o.cert = certs.at("host.pem");
    o.key = certs.at("host.key");
    o.clientCa = certs.at("ca.pem");
    RunningDemoHost demo(o);
    HostConfig c;
    c.url = "https://127.0.0.1:" + std::to_string(demo.port);
    c.caFile = certs.at("ca.pem");
    c.certFile = certs.at("terminal.pem");
    c.keyFile = certs.at("terminal.key");
    auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "ok") << a->problem;

    HostConfig noCertificate = c;
    noCertificate.certFile.clear();
    noCertificate.keyFile.clear();
    a = await(*makeHttpHost(noCertificate, {})->start(request("saldo")));
    EXPECT_EQ(a->outcome, "error") << "a terminal without its certificate is not served";

    HostConfig wrongCa = c;
    wrongCa.caFile = certs.at("other.pem");
    a = await(*makeHttpHost(wrongCa, {})->start(request("saldo")));
    EXPECT_EQ(a->outcome, "error");
    EXPECT_THAT(a->problem, HasSubstr("could not be asked")) << "the host's certificate is checked";
    EXPECT_EQ(demo.host.answered(), 1);
}

}  // namespace
}  // namespace rosto::host
