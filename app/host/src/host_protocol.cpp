#include "rosto/host/host_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "rosto/core/text.hpp"

namespace rosto::host {

namespace {

using nlohmann::json;

// The largest whole number a host may send (a balance in centavos of a quadrillion reais, an
// account number): every double holds it exactly, and every format writes it.
constexpr std::uint64_t kMaxWholeNumber = 999'999'999'999'999;

bool plainName(const std::string& name) {
    return !name.empty() && name.size() <= dialogue::kMaxNameCharacters &&
           std::all_of(name.begin(), name.end(), [](char c) {
               return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
           });
}

json objectOf(const dialogue::SecretSlots& slots) {
    json out = json::object();
    for (const auto& [name, value] : slots) {
        out[name] = dialogue::fromSecret(value);
    }
    return out;
}

// { name: "text" or number, … } into `out`; a problem when it is not that, or too large.
std::string readValues(const json& in, const std::string& what, dialogue::SecretSlots& out) {
    if (!in.is_object()) {
        return what + " is not an object";
    }
    if (in.size() > dialogue::kMaxHostValues) {
        return what + " has more than " + std::to_string(dialogue::kMaxHostValues) + " entries";
    }
    for (const auto& [name, value] : in.items()) {
        if (!plainName(name)) {
            return what + " has a name that is not a-z, 0-9 and _";
        }
        std::string text;
        if (value.is_string()) {
            // what a customer will see and hear: no NUL, escape, bidi override or zero-width
            // character, whatever the host sent
            text = core::text::cleanedForShow(value.get<std::string>());
        } else if (value.is_number_unsigned() ? value.get<std::uint64_t>() > kMaxWholeNumber
                   : value.is_number_integer()
                       ? value.get<std::int64_t>() > static_cast<std::int64_t>(kMaxWholeNumber) ||
                             value.get<std::int64_t>() < -static_cast<std::int64_t>(kMaxWholeNumber)
                       : value.is_number_float() &&
                             !(std::abs(value.get<double>()) <= kMaxWholeNumber)) {
            return what + "." + name + " is a number out of range (at most " +
                   std::to_string(kMaxWholeNumber) + " either side of zero)";
        } else if (value.is_number_unsigned()) {
            text = std::to_string(value.get<std::uint64_t>());
        } else if (value.is_number_integer()) {
            text = std::to_string(value.get<std::int64_t>());
        } else if (value.is_number()) {
            text = value.dump();
        } else {
            return what + "." + name + " is not text or a number";
        }
        if (text.size() > dialogue::kMaxValueCharacters) {
            return what + "." + name + " is longer than " +
                   std::to_string(dialogue::kMaxValueCharacters) + " bytes";
        }
        out[name] = dialogue::toSecret(text);
    }
    return {};
}

}  // namespace

std::string callIdOf(const dialogue::HostRequest& request, const Caller& caller) {
    return caller.session + "-" + std::to_string(request.id);
}

std::string cancelJson(const dialogue::HostRequest& request, const Caller& caller,
                       dialogue::CancelReason reason) {
    return json{{"version", kProtocolVersion},
                {"terminal", caller.terminal},
                {"session", caller.session},
                {"call", request.id},
                {"id", callIdOf(request, caller)},
                {"service", request.service},
                {"reason", dialogue::reasonName(reason)}}
        .dump();
}

dialogue::SecretString requestJson(const dialogue::HostRequest& request, const Caller& caller) {
    const json envelope = {{"version", kProtocolVersion},
                           {"terminal", caller.terminal},
                           {"session", caller.session},
                           {"call", request.id},
                           {"id", callIdOf(request, caller)},
                           {"kind", request.kind == dialogue::Call::Kind::Wait ? "wait" : "call"},
                           {"service", request.service},
                           {"slots", json::object()},
                           {"timeout_s", request.timeout.count()}};
    // the slots' values are written here, into secret memory, never into nlohmann's strings
    // (freed as they are): the rest of the message is no one's secret
    const std::string outside = envelope.dump();
    const std::string slotsKey = ",\"slots\":{}";
    const size_t at = outside.find(slotsKey);
    dialogue::SecretString body(outside.data(), at + slotsKey.size() - 1);
    body.reserve(outside.size() + 64 * (request.sent.size() + 1));
    bool first = true;
    for (const auto& [name, value] : request.sent) {
        body += first ? "\"" : ",\"";
        first = false;
        body.append(name.data(), name.size());  // a plain name: nothing to escape
        body += "\":\"";
        for (const char c : value) {
            char escaped[8];
            if (c == '"' || c == '\\') {
                body += '\\';
                body += c;
            } else if (static_cast<unsigned char>(c) < 0x20) {
                std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
                body += escaped;
            } else {
                body += c;
            }
        }
        body += '"';
    }
    body.append(outside.data() + at + slotsKey.size() - 1,
                outside.size() - at - slotsKey.size() + 1);
    return body;
}

namespace {

// The envelope both requests share, checked field by field as the schemas say: nullopt with
// `problem` naming the first field at fault.
struct Envelope {
    Caller caller;
    std::uint64_t call = 0;
    std::string id;
    std::string service;
};

std::optional<Envelope> envelopeOf(const json& in, const std::vector<std::string>& fields,
                                   std::string& problem) {
    for (const auto& [field, _] : in.items()) {
        if (std::find(fields.begin(), fields.end(), field) == fields.end()) {
            problem = "'" + core::text::oneLine(field, 64) + "' is not a field of the request";
            return std::nullopt;
        }
    }
    for (const auto& field : fields) {
        if (!in.contains(field)) {
            problem = field + " is missing";
            return std::nullopt;
        }
    }
    const auto text = [&](const char* key, size_t most) -> std::optional<std::string> {
        const json& v = in.at(key);
        if (!v.is_string() || v.get<std::string>().empty() || v.get<std::string>().size() > most) {
            problem = std::string(key) + " is not text of 1 to " + std::to_string(most) + " bytes";
            return std::nullopt;
        }
        return v.get<std::string>();
    };
    if (!in.at("version").is_number_integer() || in.at("version").get<long long>() != 1) {
        problem = "version is not 1";
        return std::nullopt;
    }
    Envelope e;
    const auto terminal = text("terminal", 255);
    const auto session = terminal ? text("session", 64) : std::nullopt;
    const auto id = session ? text("id", 100) : std::nullopt;
    const auto service = id ? text("service", 64) : std::nullopt;
    if (!service) {
        return std::nullopt;
    }
    if (!plainName(*service)) {
        problem = "service is not a name (a-z, 0-9 and _)";
        return std::nullopt;
    }
    if (!in.at("call").is_number_unsigned() || in.at("call").get<std::uint64_t>() == 0) {
        problem = "call is not a whole number from 1";
        return std::nullopt;
    }
    e.caller = {*terminal, *session};
    e.call = in.at("call").get<std::uint64_t>();
    e.id = *id;
    e.service = *service;
    return e;
}

}  // namespace

std::optional<ReceivedRequest> requestFromJson(const std::string& body, std::string& problem) {
    const json in = json::parse(body, nullptr, false);
    if (in.is_discarded() || !in.is_object()) {
        problem = "the body is not a JSON object";
        return std::nullopt;
    }
    const auto e = envelopeOf(
        in,
        {"version", "terminal", "session", "call", "id", "kind", "service", "slots", "timeout_s"},
        problem);
    if (!e) {
        return std::nullopt;
    }
    ReceivedRequest r;
    const json& kind = in.at("kind");
    if (!kind.is_string() || (kind != "call" && kind != "wait")) {
        problem = "kind is not call or wait";
        return std::nullopt;
    }
    const json& timeout = in.at("timeout_s");
    if (!timeout.is_number() || !(timeout.get<double>() > 0) ||
        timeout.get<double>() > dialogue::kMaxCallTimeoutS) {
        problem = "timeout_s is not a number of seconds above 0 and at most 300";
        return std::nullopt;
    }
    const json& slots = in.at("slots");
    if (!slots.is_object()) {
        problem = "slots is not an object";
        return std::nullopt;
    }
    for (const auto& [name, value] : slots.items()) {
        if (!value.is_string()) {
            problem =
                "slots." + core::text::oneLine(name, 64) + " is not text (slots are sent as typed)";
            return std::nullopt;
        }
    }
    problem = readValues(slots, "slots", r.request.sent);
    if (!problem.empty()) {
        return std::nullopt;
    }
    r.request.service = e->service;
    r.request.kind = kind == "wait" ? dialogue::Call::Kind::Wait : dialogue::Call::Kind::Call;
    r.request.id = e->call;
    r.request.timeout = core::Seconds(timeout.get<double>());
    r.caller = e->caller;
    r.id = e->id;
    return r;
}

std::optional<ReceivedCancel> cancelFromJson(const std::string& body, std::string& problem) {
    const json in = json::parse(body, nullptr, false);
    if (in.is_discarded() || !in.is_object()) {
        problem = "the body is not a JSON object";
        return std::nullopt;
    }
    const auto e = envelopeOf(
        in, {"version", "terminal", "session", "call", "id", "service", "reason"}, problem);
    if (!e) {
        return std::nullopt;
    }
    const json& reason = in.at("reason");
    if (!reason.is_string() || (reason != "customer" && reason != "timeout")) {
        problem = "reason is not customer or timeout";
        return std::nullopt;
    }
    return ReceivedCancel{e->call, e->id, e->service, e->caller, reason.get<std::string>()};
}

std::string answerJson(const dialogue::HostAnswer& answer) {
    json body = {{"outcome", answer.outcome}};
    if (!answer.values.empty()) {
        body["values"] = objectOf(answer.values);
    }
    if (!answer.lists.empty()) {
        json lists = json::object();
        for (const auto& [name, items] : answer.lists) {
            json array = json::array();
            for (const auto& item : items) {
                array.push_back(objectOf(item));
            }
            lists[name] = array;
        }
        body["lists"] = lists;
    }
    if (!answer.problem.empty()) {
        body["message"] = answer.problem;
    }
    return body.dump();
}

dialogue::HostAnswer answerFromJson(const std::string& body) {
    if (body.size() > kMaxResponseBytes) {
        return dialogue::hostInvalid("the host's answer is larger than 1 MB");
    }
    const json in = json::parse(body, nullptr, false);
    if (in.is_discarded() || !in.is_object()) {
        return dialogue::hostInvalid("the host's answer is not a JSON object");
    }
    dialogue::HostAnswer a;
    for (const auto& [field, _] : in.items()) {  // the schema's additionalProperties: false
        if (field != "outcome" && field != "values" && field != "lists" && field != "message") {
            return dialogue::hostInvalid(
                "the host's answer has a field the contract does not know (outcome, values, "
                "lists and message only)");
        }
    }
    const auto outcome = in.find("outcome");
    if (outcome == in.end() || !outcome->is_string()) {
        return dialogue::hostInvalid("the host's answer has no outcome (a name, e.g. \"ok\")");
    }
    if (!plainName(outcome->get<std::string>())) {
        std::string lower = outcome->get<std::string>();
        for (char& c : lower) {
            c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
        }
        return dialogue::hostInvalid(
            plainName(lower) ? "the host's answer has its outcome in capitals: outcomes are "
                               "lower case (\"" +
                                   lower + "\")"
                             : "the host's answer has an outcome that is not a name (lower-case "
                               "a-z, digits and _, e.g. \"ok\")");
    }
    a.outcome = outcome->get<std::string>();
    if (const auto values = in.find("values"); values != in.end()) {
        if (const std::string p = readValues(*values, "values", a.values); !p.empty()) {
            return dialogue::hostInvalid("the host's answer: " + p);
        }
    }
    if (const auto lists = in.find("lists"); lists != in.end()) {
        if (!lists->is_object() || lists->size() > dialogue::kMaxHostValues) {
            return dialogue::hostInvalid("the host's answer: lists is not an object of lists");
        }
        for (const auto& [name, items] : lists->items()) {
            if (!plainName(name) || !items.is_array() || items.size() > dialogue::kMaxListItems) {
                return dialogue::hostInvalid(
                    "the host's answer: a list that is not a name with "
                    "at most " +
                    std::to_string(dialogue::kMaxListItems) + " items");
            }
            dialogue::HostList& list = a.lists[name];
            for (const auto& item : items) {
                dialogue::SecretSlots fields;
                if (const std::string p = readValues(item, "lists." + name + "[]", fields);
                    !p.empty()) {
                    return dialogue::hostInvalid("the host's answer: " + p);
                }
                list.push_back(std::move(fields));
            }
        }
    }
    if (a.outcome == "error") {
        const auto message = in.find("message");
        a.problem = message != in.end() && message->is_string()
                        ? "the host: " + core::text::oneLine(message->get<std::string>(), 200)
                        : "the host answered error";
    }
    return a;
}

}  // namespace rosto::host
