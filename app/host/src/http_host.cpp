#include "rosto/host/http_host.hpp"

#include <arpa/inet.h>
#include <curl/curl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "curl_memory.hpp"
#include "rosto/core/error.hpp"
#include "rosto/host/host_protocol.hpp"

namespace rosto::host {

namespace {

// What a call's thread and the kiosk share: the answer once there, and the kiosk giving up.
struct CallState {
    std::mutex mutex;
    std::optional<dialogue::HostAnswer> answer;
    std::atomic<bool> cancelled{false};
};

// The calls still running, so that the host is not destroyed under them.
struct InFlight {
    std::mutex mutex;
    std::condition_variable done;
    int running = 0;
};

size_t collect(char* data, size_t size, size_t count, void* user) {
    auto* body = static_cast<std::string*>(user);
    const size_t bytes = size * count;
    if (body->size() + bytes > kMaxResponseBytes) {
        return 0;  // more than a host may answer: curl stops with CURLE_WRITE_ERROR
    }
    body->append(data, bytes);
    return bytes;
}

int progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
    return static_cast<CallState*>(user)->cancelled.load() ? 1 : 0;
}

struct Settings {
    Endpoint endpoint;
    HostConfig config;
    std::string sessionPrefix;  // this run's, so that sessions of two runs never share a name
};

bool loopback(const in_addr& a) {
    return (ntohl(a.s_addr) >> 24) == 127;  // 127.0.0.0/8
}
bool loopback(const in6_addr& a) {
    return IN6_IS_ADDR_LOOPBACK(&a);
}

bool loopbackAddress(const sockaddr* address) {
    if (address->sa_family == AF_INET) {
        return loopback(reinterpret_cast<const sockaddr_in*>(address)->sin_addr);
    }
    return address->sa_family == AF_INET6 &&
           loopback(reinterpret_cast<const sockaddr_in6*>(address)->sin6_addr);
}

// libcurl's own words on a failure, as " (…)" after ours; nothing when it said nothing.
std::string detailOf(const char* detail) {
    return detail[0] != '\0' ? std::string(" (") + detail + ")" : "";
}

// Plain http that was taken for loopback must reach a loopback address: whatever a resolver
// made of the name, nothing leaves the machine.
curl_socket_t openLoopbackOnly(void*, curlsocktype, curl_sockaddr* address) {
    if (!loopbackAddress(&address->addr)) {
        return CURL_SOCKET_BAD;
    }
    return ::socket(address->family, address->socktype, address->protocol);
}

// What the TLS check refused, in words an operator can act on.
std::string tlsProblem(CURLcode code, long verifyResult, const Settings& s, const char* detail) {
    const std::string why = detailOf(detail);
    const std::string trusted = s.config.systemCa
                                    ? "a CA of the system store"
                                    : "the trusted CA (" + s.config.caFile.string() + ")";
    if (code == CURLE_SSL_CACERT_BADFILE) {
        return s.config.systemCa
                   ? "the system's CA store cannot be read" + why
                   : "the CA file " + s.config.caFile.string() + " is not a PEM certificate" + why;
    }
    if (code == CURLE_SSL_CERTPROBLEM) {
        return "the terminal's certificate or key cannot be used" + why;
    }
    // OpenSSL's X509_V_ERR_* codes; libcurl checks the name itself once the chain holds and
    // leaves 0 or 1 there
    const bool name = verifyResult <= 1 || verifyResult == 62 || verifyResult == 64;
    if (name) {
        return "the host's certificate does not name " + s.endpoint.hostName + why;
    }
    switch (verifyResult) {
        case 9:  // X509_V_ERR_CERT_NOT_YET_VALID
            return "the host's certificate is not valid yet" + why;
        case 10:  // X509_V_ERR_CERT_HAS_EXPIRED
            return "the host's certificate has expired" + why;
        default:
            return "the host's certificate is not signed by " + trusted + why;
    }
}

bool connectionFailed(CURLcode code) {
    return code == CURLE_COULDNT_CONNECT || code == CURLE_COULDNT_RESOLVE_HOST ||
           code == CURLE_SEND_ERROR;
}

// Where a call may go and whom it trusts: the host's own transport, no proxy unless kiosk.conf
// names one (http_proxy, ALL_PROXY and the like are not read), host_ca alone unless the system
// store is asked for (libcurl's built-in CA folder, /etc/ssl/certs, would let any public CA stand
// in for the bank's), loopback held to loopback addresses.
void reachOnlyTheHost(CURL* curl, const Settings& s) {
    curl_easy_setopt(curl, CURLOPT_PROXY, s.config.proxy.c_str());
    if (s.config.proxy.empty()) {
        curl_easy_setopt(curl, CURLOPT_NOPROXY, "*");
    } else {
        curl_easy_setopt(curl, CURLOPT_HTTPPROXYTUNNEL, 1L);
    }
    if (s.endpoint.kind == Endpoint::Kind::Http && s.endpoint.loopback) {
        curl_easy_setopt(curl, CURLOPT_OPENSOCKETFUNCTION, openLoopbackOnly);
    }
    if (s.endpoint.kind == Endpoint::Kind::UnixSocket) {
        curl_easy_setopt(curl, CURLOPT_UNIX_SOCKET_PATH, s.endpoint.socketPath.c_str());
    }
    if (s.endpoint.kind != Endpoint::Kind::Https) {
        return;
    }
    if (!s.config.systemCa) {
        curl_easy_setopt(curl, CURLOPT_CAINFO, s.config.caFile.c_str());
        curl_easy_setopt(curl, CURLOPT_CAPATH, nullptr);
    }
    curl_easy_setopt(curl, CURLOPT_SSL_VERIFYPEER, 1L);
    curl_easy_setopt(curl, CURLOPT_SSL_VERIFYHOST, 2L);
    if (!s.config.certFile.empty()) {
        curl_easy_setopt(curl, CURLOPT_SSLCERT, s.config.certFile.c_str());
        curl_easy_setopt(curl, CURLOPT_SSLKEY, s.config.keyFile.c_str());
    }
}

// Why a call that libcurl ended with `code` failed, for the log, as the kind of failure the
// script may branch on: no answer in time, no connection (nothing was done), or an answer that
// cannot be read.
dialogue::HostAnswer failureOf(CURLcode code, long verifyResult, const Settings& s,
                               const char* detail, core::Seconds timeout) {
    if (code == CURLE_WRITE_ERROR || code == CURLE_FILESIZE_EXCEEDED) {
        return dialogue::hostInvalid("the host's answer is larger than 1 MB");
    }
    if (code == CURLE_OPERATION_TIMEDOUT) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", timeout.count());
        return dialogue::hostError(std::string("the host gave no answer in ") + seconds + " s",
                                   dialogue::kOutcomeTimeout);
    }
    if (code == CURLE_PEER_FAILED_VERIFICATION || code == CURLE_SSL_CACERT_BADFILE ||
        code == CURLE_SSL_CERTPROBLEM) {
        return dialogue::hostUnreachable("the host could not be asked: " +
                                         tlsProblem(code, verifyResult, s, detail));
    }
    if (code == CURLE_COULDNT_CONNECT && s.endpoint.kind == Endpoint::Kind::Http &&
        s.endpoint.loopback) {
        return dialogue::hostUnreachable("the host could not be asked: nothing answers at " +
                                         s.endpoint.hostName +
                                         " on this machine (or it is not a loopback address)");
    }
    return dialogue::hostUnreachable(std::string("the host could not be asked: ") +
                                     curl_easy_strerror(code) + detailOf(detail));
}

// One POST of `body` to `url`, tried once more when `retry` and the connection could not be
// made (a query, or a cancel: nothing changes twice).
dialogue::HostAnswer post(const Settings& s, const std::string& url,
                          const dialogue::SecretString& body, const std::string& callId,
                          core::Seconds timeout, bool retry, CallState& state) {
    const std::string idHeader = "Idempotency-Key: " + callId;
    for (int attempt = 0;; ++attempt) {
        CURL* curl = curl_easy_init();
        if (curl == nullptr) {
            return dialogue::hostUnreachable("libcurl could not start a call");
        }
        std::string received;
        char detail[CURL_ERROR_SIZE] = {};
        curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
        headers = curl_slist_append(headers, "Accept: application/json");
        headers = curl_slist_append(headers, idHeader.c_str());
        curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
        curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
        curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.c_str());
        curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(body.size()));
        curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, collect);
        curl_easy_setopt(curl, CURLOPT_WRITEDATA, &received);
        curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
        curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, progress);
        curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &state);
        curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
        curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L);
        curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
        curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, detail);
        curl_easy_setopt(curl, CURLOPT_MAXFILESIZE_LARGE,
                         static_cast<curl_off_t>(kMaxResponseBytes));
        curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                         static_cast<long>(s.config.connectTimeoutS * 1000));
        curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS,
                         static_cast<long>(core::Millis(timeout).count()));
        reachOnlyTheHost(curl, s);
        const CURLcode code = curl_easy_perform(curl);
        long status = 0;
        long verifyResult = 0;
        curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
        curl_easy_getinfo(curl, CURLINFO_SSL_VERIFYRESULT, &verifyResult);
        curl_slist_free_all(headers);
        curl_easy_cleanup(curl);
        if (code != CURLE_OK) {
            dialogue::wipe(received);
            // a call that changes something is never sent twice: it may have arrived
            if (retry && attempt == 0 && connectionFailed(code) && !state.cancelled) {
                continue;
            }
            return failureOf(code, verifyResult, s, detail, timeout);
        }
        if (status != 200) {
            dialogue::wipe(received);
            return dialogue::hostError("the host answered HTTP " + std::to_string(status));
        }
        dialogue::HostAnswer answer = answerFromJson(received);
        dialogue::wipe(received);
        return answer;
    }
}

dialogue::HostAnswer perform(const Settings& s, const dialogue::HostRequest& request,
                             CallState& state) {
    if (request.secret && !mayCarrySecrets(s.endpoint)) {
        return dialogue::hostUnreachable(
            "a secret slot is sent only over https, a Unix socket or "
            "loopback; the host is plain http elsewhere");
    }
    const Caller caller{s.config.terminal, s.sessionPrefix + std::to_string(request.session)};
    return post(s, s.endpoint.base + "/v1/calls/" + request.service, requestJson(request, caller),
                callIdOf(request, caller), request.timeout, request.idempotent, state);
}

// How long a cancel may take: the host only marks the call.
constexpr core::Seconds kCancelTimeout{10};

dialogue::HostAnswer performCancel(const Settings& s, const dialogue::HostRequest& request,
                                   dialogue::CancelReason reason, CallState& state) {
    const Caller caller{s.config.terminal, s.sessionPrefix + std::to_string(request.session)};
    const std::string body = cancelJson(request, caller, reason);
    return post(s, s.endpoint.base + "/v1/calls/" + request.service + "/cancel",
                dialogue::SecretString(body.data(), body.size()), callIdOf(request, caller),
                kCancelTimeout, true, state);
}

class HttpCall : public dialogue::PendingCall {
  public:
    explicit HttpCall(std::shared_ptr<CallState> state) : state_(std::move(state)) {}
    ~HttpCall() override { state_->cancelled = true; }
    std::optional<dialogue::HostAnswer> poll() override {
        std::lock_guard<std::mutex> lock(state_->mutex);
        std::optional<dialogue::HostAnswer> a = std::move(state_->answer);
        state_->answer.reset();
        return a;
    }
    void cancel() override { state_->cancelled = true; }

  private:
    std::shared_ptr<CallState> state_;
};

class HttpHost : public dialogue::Host {
  public:
    explicit HttpHost(Settings settings)
        : settings_(std::make_shared<Settings>(std::move(settings))),
          inFlight_(std::make_shared<InFlight>()) {}
    ~HttpHost() override {
        // the calls were cancelled by their handles; each ends within a second (curl's
        // progress callback)
        std::unique_lock<std::mutex> lock(inFlight_->mutex);
        inFlight_->done.wait_for(lock, std::chrono::seconds(3),
                                 [&] { return inFlight_->running == 0; });
    }
    std::unique_ptr<dialogue::PendingCall> start(const dialogue::HostRequest& request) override {
        return run(
            [request](const Settings& s, CallState& state) { return perform(s, request, state); });
    }
    std::unique_ptr<dialogue::PendingCall> cancel(const dialogue::HostRequest& request,
                                                  dialogue::CancelReason reason) override {
        return run([request, reason](const Settings& s, CallState& state) {
            return performCancel(s, request, reason, state);
        });
    }

  private:
    // `work` on a thread of its own; its answer is the handle's.
    template <typename Work>
    std::unique_ptr<dialogue::PendingCall> run(Work work) {
        auto state = std::make_shared<CallState>();
        {
            std::lock_guard<std::mutex> lock(inFlight_->mutex);
            ++inFlight_->running;
        }
        std::thread([settings = settings_, inFlight = inFlight_, state, work] {
            dialogue::HostAnswer answer = work(*settings, *state);
            {
                std::lock_guard<std::mutex> lock(state->mutex);
                if (!state->cancelled) {
                    state->answer = std::move(answer);
                }
            }
            std::lock_guard<std::mutex> lock(inFlight->mutex);
            --inFlight->running;
            inFlight->done.notify_all();
        }).detach();
        return std::make_unique<HttpCall>(state);
    }

    std::shared_ptr<const Settings> settings_;
    std::shared_ptr<InFlight> inFlight_;
};

void mustRead(const std::filesystem::path& file, const std::string& what) {
    if (!std::ifstream(file)) {
        throw ConfigError(what, "cannot read " + file.string());
    }
}

// An address written as such (127.0.0.0/8, [::1]) or the name RFC 6761 reserves for loopback:
// "127.attacker.example" is a name like any other, and a resolver may send it anywhere.
bool loopbackName(const std::string& hostName) {
    if (hostName == "localhost") {
        return true;
    }
    in_addr v4{};
    if (::inet_pton(AF_INET, hostName.c_str(), &v4) == 1) {
        return loopback(v4);
    }
    in6_addr v6{};
    return hostName.size() > 2 && hostName.front() == '[' && hostName.back() == ']' &&
           ::inet_pton(AF_INET6, hostName.substr(1, hostName.size() - 2).c_str(), &v6) == 1 &&
           loopback(v6);
}

// What the process's own sandbox (the unit's RestrictAddressFamilies= and IPAddressDeny=) will
// refuse to every call, found at start instead of at the first customer's.
std::string sandboxProblem(const Endpoint& e) {
    if (e.kind == Endpoint::Kind::UnixSocket) {
        return {};
    }
    const bool v6 = e.hostName.front() == '[';
    const int fd = ::socket(v6 ? AF_INET6 : AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        return errno == EAFNOSUPPORT || errno == EPERM || errno == EACCES
                   ? "this process may not open IP sockets (the unit's RestrictAddressFamilies=: "
                     "add AF_INET AF_INET6)"
                   : "";
    }
    std::string problem;
    if (e.loopback) {
        // an empty datagram to the discard port on this machine: refused with EPERM when the
        // cgroup's IP filter (IPAddressDeny=any) drops loopback too
        sockaddr_in6 six{};
        sockaddr_in four{};
        six.sin6_family = AF_INET6;
        six.sin6_addr = in6addr_loopback;
        six.sin6_port = htons(9);
        four.sin_family = AF_INET;
        four.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        four.sin_port = htons(9);
        const auto* to =
            v6 ? reinterpret_cast<const sockaddr*>(&six) : reinterpret_cast<const sockaddr*>(&four);
        if (::sendto(fd, "", 0, 0, to, v6 ? sizeof six : sizeof four) < 0 && errno == EPERM) {
            problem =
                "this process may not reach loopback (the unit's IPAddressDeny=any: add "
                "IPAddressAllow=localhost)";
        }
    }
    ::close(fd);
    return problem;
}

}  // namespace

Endpoint endpointOf(const std::string& url, const std::string& what) {
    Endpoint e;
    const auto startsWith = [&](const char* prefix) { return url.rfind(prefix, 0) == 0; };
    if (startsWith("unix:")) {
        e.kind = Endpoint::Kind::UnixSocket;
        e.socketPath = url.substr(5);
        e.base = "http://localhost";
        if (e.socketPath.empty() || e.socketPath[0] != '/') {
            throw ConfigError(what, "expected unix:/path/to/socket, found '" + url + "'");
        }
        return e;
    }
    const bool https = startsWith("https://");
    if (!https && !startsWith("http://")) {
        throw ConfigError(what,
                          "expected an https:// URL, http://127.0.0.1:PORT or "
                          "unix:/path/to/socket, found '" +
                              url.substr(0, 80) + "'");
    }
    e.kind = https ? Endpoint::Kind::Https : Endpoint::Kind::Http;
    e.base = url;
    while (!e.base.empty() && e.base.back() == '/') {
        e.base.pop_back();
    }
    const std::string rest = url.substr(https ? 8 : 7);
    const std::string authority = rest.substr(0, rest.find('/'));
    const std::string hostName = authority.rfind('[', 0) == 0
                                     ? authority.substr(0, authority.find(']') + 1)
                                     : authority.substr(0, authority.find(':'));
    if (hostName.empty() || authority.find('@') != std::string::npos) {
        throw ConfigError(what, "no host name in '" + url.substr(0, 80) + "'");
    }
    e.hostName = hostName;
    e.loopback = loopbackName(hostName);
    return e;
}

bool mayCarrySecrets(const Endpoint& endpoint) {
    return endpoint.kind != Endpoint::Kind::Http || endpoint.loopback;
}

std::unique_ptr<dialogue::Host> makeHttpHost(const HostConfig& config, core::WarningSink warn) {
    curl_memory::start();
    Settings s;
    s.endpoint = endpointOf(config.url, "url");
    s.config = config;
    if (s.config.terminal.empty()) {  // every call names its terminal (the schema says so)
        char name[256] = {};
        s.config.terminal =
            ::gethostname(name, sizeof name - 1) == 0 && name[0] != '\0' ? name : "rosto";
    }
    if (s.endpoint.kind == Endpoint::Kind::Https) {
        if (config.caFile.empty() && !config.systemCa) {
            throw ConfigError("caFile",
                              "an https host needs the CA file that signed its certificate (or "
                              "the system's CA store, said explicitly)");
        }
        if (!config.systemCa) {
            mustRead(config.caFile, "caFile");
        }
        if (config.certFile.empty() != config.keyFile.empty()) {
            throw ConfigError("certFile and keyFile",
                              "a client certificate needs its key, and a key its certificate");
        }
        if (!config.certFile.empty()) {
            mustRead(config.certFile, "certFile");
            mustRead(config.keyFile, "keyFile");
        }
    }
    if (!config.proxy.empty()) {
        if (s.endpoint.kind != Endpoint::Kind::Https) {
            throw ConfigError("proxy",
                              "a proxy is used only for an https host (a tunnel it cannot read); "
                              "the host is " +
                                  config.url.substr(0, 80));
        }
        if (config.proxy.rfind("http://", 0) != 0 && config.proxy.rfind("https://", 0) != 0) {
            throw ConfigError("proxy", "expected http://proxy:port or https://proxy:port, found '" +
                                           config.proxy.substr(0, 80) + "'");
        }
    }
    if (s.endpoint.kind == Endpoint::Kind::Http && !s.endpoint.loopback && warn) {
        warn("host: " + config.url +
             " is plain http to another machine: calls that send a secret slot will be refused");
    }
    if (const std::string blocked = sandboxProblem(s.endpoint); !blocked.empty() && warn) {
        warn("host: " + config.url + " cannot be asked: " + blocked);
    }
    // 48 random bits: a call's id ("<prefix><session>-<call>") is not met again by this
    // terminal's next runs, however many, within any host's memory of ids
    std::random_device random;
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "%06x%06x-", random() & 0xFFFFFFu, random() & 0xFFFFFFu);
    s.sessionPrefix = prefix;
    return std::make_unique<HttpHost>(std::move(s));
}

}  // namespace rosto::host
