#pragma once

// The terminal's host over HTTP/1.1 and JSON, through libcurl (linked here and nowhere else):
// an https:// URL with the bank network's CA and the terminal's own certificate and key (mutual
// TLS), plain http:// to the terminal itself (loopback), or a Unix domain socket
// (unix:/run/terminal.sock) for software on the same terminal. Each call runs on a thread of its
// own; the kiosk's frame loop only looks at it.

#include <filesystem>
#include <memory>
#include <string>

#include "rosto/core/error.hpp"
#include "rosto/core/log.hpp"
#include "rosto/dialogue/host.hpp"

namespace rosto::host {

struct HostConfig {
    std::string url;               // https://host:port/base, http://127.0.0.1:port/base, unix:/path
    std::filesystem::path caFile;  // https: the only CA trusted to sign the host's certificate
    bool systemCa = false;         // https: the system's CA store instead (kiosk.conf says so)
    std::filesystem::path certFile;  // https: the terminal's certificate (mutual TLS)
    std::filesystem::path keyFile;   // … and its private key
    std::string terminal;            // the terminal's name, sent with every call
    // https: the proxy kiosk.conf names (a tunnel, CONNECT); none otherwise, whatever the
    // environment says
    std::string proxy;
    double connectTimeoutS = 3;
};

// A setting that cannot work: the HostConfig field at fault ("url", "caFile", "certFile and
// keyFile", "proxy") and why, for the caller to name as its user knows it (a kiosk.conf key and
// line, a flag). what() is "FIELD: WHY".
class ConfigError : public core::InputError {
  public:
    ConfigError(std::string field, std::string why)
        : core::InputError(field + ": " + why), field_(std::move(field)), why_(std::move(why)) {}
    const std::string& field() const { return field_; }
    const std::string& why() const { return why_; }

  private:
    std::string field_, why_;
};

// Where a call goes: the parts of `url` the client uses.
struct Endpoint {
    enum class Kind { Https, Http, UnixSocket };
    Kind kind = Kind::Https;
    std::string base;        // the URL calls are made under (for a socket, http://localhost)
    std::string socketPath;  // UnixSocket only
    std::string hostName;    // as written in the URL ([::1] with its brackets)
    // http to an address of 127.0.0.0/8, [::1] or localhost: decided by the address as written,
    // never by a name's prefix, and held again at connect time by the address reached
    bool loopback = false;
};

// ConfigError for field `what` when the URL is not one of the three forms.
Endpoint endpointOf(const std::string& url, const std::string& what);

// A secret slot may go only where no one between can read it.
bool mayCarrySecrets(const Endpoint& endpoint);

// ConfigError for a configuration that cannot work (an https URL without its CA, a client
// certificate without its key, files that cannot be read).
std::unique_ptr<dialogue::Host> makeHttpHost(const HostConfig& config, core::WarningSink warn);

}  // namespace rosto::host
