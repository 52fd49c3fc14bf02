// The HTTP client against real servers: the reference host over loopback and over TLS with
// client certificates, a Unix domain socket, and servers that misbehave (too large, too slow,
// a wrong status, a redirect). No fake of libcurl.

#include "rosto/host/http_host.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

#include "curl_memory.hpp"
#include "dialogue/dialogue_support.hpp"
#include "rosto/core/error.hpp"
#include "rosto/demo_host/demo_host.hpp"
#include "support/json_schema.hpp"
#include "support/scoped_env.hpp"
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
    r.timeout = core::Seconds(3);
    return r;
}

// The reference host on a free loopback port, served on a thread of its own.
struct RunningDemoHost {
    test::ScriptFixture fixture{kScript, kData};
    std::mutex mutex;
    std::string log;  // what the host's journal says
    demo_host::DemoHost host;
    int port;
    std::thread thread;
    explicit RunningDemoHost(demo_host::DemoHostOptions o = {})
        : host(fixture.script(), o,
               [this](const std::string& line) {
                   std::lock_guard<std::mutex> lock(mutex);
                   log += line + "\n";
               }),
          port(host.bind()),
          thread([this] { host.serve(); }) {}
    std::string logged() {
        std::lock_guard<std::mutex> lock(mutex);
        return log;
    }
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

TEST(HttpHost, WhatLibcurlHeldOfACallIsWipedBeforeItIsFreed) {
    RunningDemoHost demo;
    HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(demo.port);
    const auto host = makeHttpHost(c, {});
    std::atomic<int> heldBefore{0}, heldAfter{0};
    curl_memory::watchFreedBlocks([&](std::string_view block, bool wiped) {
        if (block.find("739184") != std::string_view::npos) {
            ++(wiped ? heldAfter : heldBefore);
        }
    });
    dialogue::HostRequest r = request("saldo", true);
    r.sent["conta"] = dialogue::toSecret("739184");
    const auto a = await(*host->start(r));
    curl_memory::watchFreedBlocks({});
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "ok") << a->problem;
    EXPECT_GT(heldBefore.load(), 0) << "libcurl's request buffer is given back through the hook";
    EXPECT_EQ(heldAfter.load(), 0) << "and wiped before it is freed";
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

TEST(HttpHost, AConfigurationThatCannotWorkIsRefusedWithItsField) {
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
    EXPECT_THAT(refused(c), HasSubstr("caFile: an https host needs the CA file"));
    c.caFile = "/nonexistent/ca.pem";
    EXPECT_THAT(refused(c), HasSubstr("caFile: cannot read"));
    c.url = "unix:relative.sock";
    EXPECT_THAT(refused(c), HasSubstr("expected unix:/path/to/socket"));
    try {
        c.url = "https://banco.exemplo";
        c.caFile.clear();
        makeHttpHost(c, {});
        ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(e.field(), "caFile") << "the field, for the caller to name as its user knows it";
        EXPECT_THAT(e.why(), HasSubstr("an https host needs the CA file"));
    }
}

TEST(HttpHost, ACallThatOutlivesItsTimeIsAnErrorAndACancelledOneAnswersNothing) {
    RunningDemoHost demo;
    HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(demo.port);
    const auto host = makeHttpHost(c, {});
    dialogue::HostRequest slow = request("lento");
    slow.timeout = core::Seconds(0.5);
    const auto late = await(*host->start(slow), 5);
    ASSERT_TRUE(late);
    EXPECT_EQ(late->outcome, "timeout");
    EXPECT_THAT(late->problem, HasSubstr("the host gave no answer in 0.5 s"));
    const auto cancelled = host->start(request("lento"));
    cancelled->cancel();
    EXPECT_FALSE(await(*cancelled, 1.5)) << "nothing after cancel";
}

// A call given up is told to the host by its id, which the call itself carried in its body and
// its Idempotency-Key: the host that had not answered yet does not act; one that had, says so.
TEST(HttpHost, ACallGivenUpIsToldToTheHostByItsId) {
    RunningDemoHost demo;
    HostConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(demo.port);
    c.terminal = "atm-03";
    const auto host = makeHttpHost(c, {});
    dialogue::HostRequest slow = request("lento");
    slow.id = 4;
    const auto call = host->start(slow);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the host has it
    call->cancel();
    const auto told = await(*host->cancel(slow, dialogue::CancelReason::Customer));
    ASSERT_TRUE(told);
    EXPECT_EQ(told->outcome, "cancelled") << told->problem;
    const std::string log = demo.logged();
    EXPECT_THAT(log, HasSubstr("cancel of lento call "));
    EXPECT_THAT(log, HasSubstr("-1-4 for terminal atm-03 (customer) → cancelled")) << log;

    const auto done = await(*host->start(request("saldo")));
    ASSERT_TRUE(done);
    const auto tooLate = await(*host->cancel(request("saldo"), dialogue::CancelReason::Timeout));
    ASSERT_TRUE(tooLate);
    EXPECT_EQ(tooLate->outcome, "too_late") << "answered already: what it did stands";
}

TEST(HttpHost, ARefusedConnectionIsAnError) {
    HostConfig c;
    c.url = "http://127.0.0.1:1";  // nothing listens on port 1
    const auto a = await(*makeHttpHost(c, {})->start(request("saldo")));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "unreachable") << "nothing was done: the script may say so";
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
    // one id for the call, its retry and its cancel, in the body and as the header
    const size_t id = body.find(R"("id":")");
    ASSERT_NE(id, std::string::npos);
    const std::string callId = body.substr(id + 6, body.find('"', id + 6) - id - 6);
    EXPECT_THAT(callId, ::testing::MatchesRegex("[0-9a-f]{12}-1-1"));
    EXPECT_THAT(server.lastRequest, HasSubstr("Idempotency-Key: " + callId + "\r\n"));
    EXPECT_EQ(server.lastRequest.substr(0, server.lastRequest.find("\r\n")).find("123456"),
              std::string::npos)
        << "a slot's value is never in the URL";
}

TEST(HttpHost, WhatAServerMayNotAnswerIsAnError) {
    // the host's own refusal is its error; an answer that cannot be read breaks the contract
    const std::tuple<std::string, std::string, std::string> cases[] = {
        {UnixServer::ok(R"({"outcome":"ok"})", "503 Service Unavailable"), "HTTP 503", "error"},
        {"HTTP/1.1 302 Found\r\nLocation: http://elsewhere/\r\nContent-Length: 0\r\n\r\n",
         "HTTP 302", "error"},
        {UnixServer::ok("<html>oops</html>"), "not a JSON object", "invalid"},
        {UnixServer::ok("{\"outcome\":\"ok\",\"values\":{\"x\":\"" + std::string(1200000, 'a') +
                        "\"}}"),
         "larger than 1 MB", "invalid"},
    };
    for (const auto& [response, why, outcome] : cases) {
        UnixServer server(response);
        HostConfig c;
        c.url = "unix:" + server.path;
        const auto a = await(*makeHttpHost(c, {})->start(request("saldo")));
        ASSERT_TRUE(a);
        EXPECT_EQ(a->outcome, outcome) << why;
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
            "-subj /CN=other-ca 2>/dev/null && "
            // a host certificate another CA signed, and that CA as a system store would hold it
            "openssl req -newkey rsa:2048 -nodes -keyout evil.key -out evil.csr -subj "
            "/CN=127.0.0.1 2>/dev/null && "
            "openssl x509 -req -in evil.csr -CA other.pem -CAkey other.key -CAcreateserial -out "
            "evil.pem -days 2 -extfile san.ext 2>/dev/null && "
            // a host certificate the right CA signed, expired since 2020
            "mkdir db && touch db/index && echo 01 > db/serial && printf '[ca]\\ndefault_ca=d\\n"
            "[d]\\ndatabase=db/index\\nnew_certs_dir=db\\nserial=db/serial\\ndefault_md=sha256\\n"
            "policy=p\\n[p]\\ncommonName=supplied\\n' > ca.cnf && "
            "openssl ca -batch -config ca.cnf -cert ca.pem -keyfile ca.key -in host.csr -out "
            "expired.pem -startdate 20200101000000Z -enddate 20200102000000Z -extfile san.ext "
            "2>/dev/null && "
            "mkdir store && cp other.pem store/ && cp other.pem store/ca-certificates.crt && "
            "openssl rehash store 2>/dev/null";
        EXPECT_EQ(std::system(script.c_str()), 0) << "openssl could not make the certificates";
    }
};

// The reference host serving `cert`, and a terminal that trusts `ca` asking it by `name`.
demo_host::DemoHostOptions servedWith(const std::filesystem::path& cert,
                                      const std::filesystem::path& key) {
    demo_host::DemoHostOptions o;
    o.cert = cert;
    o.key = key;
    return o;
}
HostConfig trusting(const std::filesystem::path& ca, int port, const char* name = "127.0.0.1") {
    HostConfig c;
    c.url = std::string("https://") + name + ":" + std::to_string(port);
    c.caFile = ca;
    return c;
}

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
    EXPECT_EQ(a->outcome, "unreachable") << "a terminal without its certificate is not served";

    HostConfig wrongCa = c;
    wrongCa.caFile = certs.at("other.pem");
    a = await(*makeHttpHost(wrongCa, {})->start(request("saldo")));
    EXPECT_EQ(a->outcome, "unreachable");
    EXPECT_THAT(a->problem, HasSubstr("could not be asked")) << "the host's certificate is checked";
    EXPECT_EQ(demo.host.answered(), 1);
}

TEST(HttpHost, TheHostsNameMustBeOnItsCertificateAndTheRefusalSaysSo) {
    Certificates certs;
    RunningDemoHost demo(servedWith(certs.at("host.pem"), certs.at("host.key")));  // 127.0.0.1's
    auto a = await(*makeHttpHost(trusting(certs.at("ca.pem"), demo.port, "localhost"), {})
                        ->start(request("saldo")));
    ASSERT_TRUE(a);
    EXPECT_THAT(a->problem, HasSubstr("the host's certificate does not name localhost"));
    a = await(
        *makeHttpHost(trusting(certs.at("other.pem"), demo.port), {})->start(request("saldo")));
    ASSERT_TRUE(a);
    EXPECT_THAT(a->problem, HasSubstr("is not signed by the trusted CA ("));
}

TEST(HttpHost, AnExpiredCertificateIsRefusedAsExpired) {
    Certificates certs;
    RunningDemoHost demo(servedWith(certs.at("expired.pem"), certs.at("host.key")));
    const auto a =
        await(*makeHttpHost(trusting(certs.at("ca.pem"), demo.port), {})->start(request("saldo")));
    ASSERT_TRUE(a);
    EXPECT_THAT(a->problem, HasSubstr("the host's certificate has expired"));
    EXPECT_EQ(demo.host.answered(), 0);
}

// Run by the next test inside a mount namespace of its own, where /etc/ssl/certs (libcurl's
// built-in CA folder on Debian) holds only the CA that signed evil.pem.
TEST(HttpHost, DISABLED_InAPrivateStoreOnlyHostCaIsTrusted) {
    const char* dir = std::getenv("ROSTO_TEST_CERTIFICATES");
    ASSERT_NE(dir, nullptr) << "run by HttpHost.ACaOfTheSystemStoreCannotStandInForHostCa";
    const std::filesystem::path at(dir);
    ASSERT_TRUE(std::filesystem::exists("/etc/ssl/certs/other.pem")) << "not the private store";
    RunningDemoHost demo(servedWith(at / "evil.pem", at / "evil.key"));
    // the bank's CA, which did not sign the host's certificate
    HostConfig c = trusting(at / "ca.pem", demo.port);
    auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "unreachable") << "a CA of the system store stood in for host_ca";
    EXPECT_THAT(a->problem, HasSubstr("is not signed by the trusted CA ("));
    HostConfig system = c;
    system.caFile.clear();
    system.systemCa = true;  // "host_ca system": the store, said explicitly
    a = await(*makeHttpHost(system, {})->start(request("saldo", true)));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->outcome, "ok") << "the store does hold the other CA: " << a->problem;
    EXPECT_EQ(demo.host.answered(), 1);
}

TEST(HttpHost, ACaOfTheSystemStoreCannotStandInForHostCa) {
    if (::geteuid() != 0) {
        GTEST_SKIP() << "a private mount namespace needs root (CI runs as root)";
    }
    Certificates certs;
    char self[4096] = {};
    ASSERT_GT(::readlink("/proc/self/exe", self, sizeof self - 1), 0);
    // unshare, sh and mount run without the preloads of a sanitizer run; the test, with them
    const std::string command =
        "preload=\"${LD_PRELOAD:-}\"; unset LD_PRELOAD; ROSTO_TEST_CERTIFICATES='" +
        certs.dir.path().string() +
        "' unshare --mount --propagation private -- sh -c 'mount --bind \"$0/store\" "
        "/etc/ssl/certs && LD_PRELOAD=\"$2\" exec \"$1\" --gtest_also_run_disabled_tests "
        "--gtest_filter=HttpHost.DISABLED_InAPrivateStoreOnlyHostCaIsTrusted' '" +
        certs.dir.path().string() + "' '" + self + "' \"$preload\" > '" +
        certs.at("run.log").string() + "' 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream log(certs.at("run.log"));
    const std::string output((std::istreambuf_iterator<char>(log)), {});
    ASSERT_EQ(status, 0) << output;
    EXPECT_THAT(output, HasSubstr("[  PASSED  ] 1 test")) << output;
}

// A proxy that nothing should reach: it counts the connections it is offered.
struct CountingProxy {
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    int port = 0;
    std::atomic<int> connections{0};
    std::thread thread;
    CountingProxy() {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
        socklen_t size = sizeof address;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
        port = ntohs(address.sin_port);
        EXPECT_EQ(::listen(fd, 4), 0);
        thread = std::thread([this] {
            while (true) {
                const int client = ::accept(fd, nullptr, nullptr);
                if (client < 0) {
                    return;
                }
                ++connections;
                ::close(client);
            }
        });
    }
    ~CountingProxy() {
        ::shutdown(fd, SHUT_RDWR);
        ::close(fd);
        thread.join();
    }
    std::string url() const { return "http://127.0.0.1:" + std::to_string(port); }
};

TEST(HttpHost, AProxyInTheEnvironmentNeverSeesACall) {
    CountingProxy proxy;
    RunningDemoHost demo;
    const std::string url = proxy.url();
    for (const char* variable : {"http_proxy", "HTTPS_PROXY", "ALL_PROXY", "all_proxy"}) {
        test::ScopedEnv set(variable, url.c_str());
        test::ScopedEnv noExceptions("no_proxy", nullptr);
        for (const char* name : {"127.0.0.1", "localhost"}) {
            HostConfig c;
            c.url = std::string("http://") + name + ":" + std::to_string(demo.port);
            const auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)));
            ASSERT_TRUE(a);
            EXPECT_EQ(a->outcome, "ok") << variable << " " << name << ": " << a->problem;
        }
    }
    EXPECT_EQ(proxy.connections.load(), 0) << "the account went to the proxy";
    EXPECT_EQ(demo.host.answered(), 8);
}

TEST(HttpHost, LoopbackIsAnAddressNotANamesPrefix) {
    for (const char* url : {"http://127.attacker.example:8098", "http://127.0.0.1.example/x",
                            "http://localhost.example", "http://0x7f.1", "http://[::2]:80"}) {
        const Endpoint e = endpointOf(url, "host");
        EXPECT_FALSE(e.loopback) << url;
        EXPECT_FALSE(mayCarrySecrets(e)) << url;
    }
    for (const char* url : {"http://127.0.0.1:8080", "http://127.9.8.7", "http://[::1]:8080/x",
                            "http://localhost:1"}) {
        EXPECT_TRUE(endpointOf(url, "host").loopback) << url;
    }
    HostConfig c;
    c.url = "http://127.attacker.example:8098";
    const auto a = await(*makeHttpHost(c, {})->start(request("saldo", true)), 2);
    ASSERT_TRUE(a) << "refused at once, without asking a resolver";
    EXPECT_THAT(a->problem, HasSubstr("a secret slot is sent only over https"));
}

TEST(HttpHost, AProxyIsOnlyWhatKioskConfNamesAndOnlyForHttps) {
    HostConfig c;
    c.url = "http://127.0.0.1:8080";
    c.proxy = "http://proxy.exemplo:3128";
    EXPECT_THROW(makeHttpHost(c, {}), core::InputError);
    Certificates certs;
    c.url = "https://127.0.0.1:8443";
    c.caFile = certs.at("ca.pem");
    c.proxy = "socks5://proxy.exemplo:1080";
    EXPECT_THROW(makeHttpHost(c, {}), core::InputError);
    c.proxy = "http://proxy.exemplo:3128";
    EXPECT_NO_THROW(makeHttpHost(c, {}));
}

}  // namespace
}  // namespace rosto::host
