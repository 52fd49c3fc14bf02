#pragma once

// The script's YAML read with positions (yaml-cpp stays in the dialogue library's sources): the
// Reader that checks values and keeps every problem with its line and column, and the readers of
// a node and its parts (node_reader.cpp).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rosto/core/text.hpp"
#include "rosto/dialogue/script.hpp"
#include "suggest.hpp"

namespace rosto::dialogue::yaml {

class Reader {
  public:
    Reader(std::string file, std::vector<Diagnostic>& out, const std::string* source = nullptr)
        : file_(std::move(file)), out_(out), source_(source) {}

    Position at(const YAML::Node& n) const {
        const YAML::Mark m = n.Mark();
        return {file_, m.line + 1, m.column + 1};
    }
    void error(const Position& where, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Error, where, message});
    }
    void warning(const Position& where, const std::string& message) {
        out_.push_back({Diagnostic::Severity::Warning, where, message});
    }

    // The keys of map `n`, each checked against `allowed`; unknown ones are reported with the
    // nearest allowed key, repeated ones too.
    // `anyKey`: the keys are names of the author's (slots), not keywords.
    std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& n,
                                                            const std::vector<std::string>& allowed,
                                                            const std::string& what,
                                                            bool anyKey = false) {
        std::vector<std::pair<std::string, YAML::Node>> result;
        if (!n.IsMap()) {
            error(at(n), what + ": expected a mapping of 'key: value' lines");
            return result;
        }
        std::set<std::string> seen;
        for (auto it = n.begin(); it != n.end(); ++it) {
            const YAML::Node key = it->first;
            if (!key.IsScalar()) {
                error(at(key), what + ": a key must be a plain word");
                continue;
            }
            const std::string name = key.Scalar();
            if (!seen.insert(name).second) {
                error(at(key), what + ": '" + name + "' given twice");
                continue;
            }
            if (!anyKey && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
                std::string best;
                size_t bestDistance = 3;
                for (const auto& candidate : allowed) {
                    const size_t d = editDistance(name, candidate);
                    if (d < bestDistance) {
                        bestDistance = d;
                        best = candidate;
                    }
                }
                std::string list;
                for (const auto& candidate : allowed) {
                    list += (list.empty() ? "" : ", ") + candidate;
                }
                error(at(key), "unknown key '" + name + "'" +
                                   (best.empty() ? "" : " — did you mean " + best + "?") + " (" +
                                   what + " takes " + list + ")");
                if (!best.empty()) {
                    meant.insert(best);
                }
                continue;
            }
            result.emplace_back(name, it->second);
        }
        return result;
    }

    std::optional<std::string> text(const YAML::Node& n, const std::string& what) {
        if (!n.IsScalar()) {
            error(at(n), what + ": expected text");
            return std::nullopt;
        }
        return n.Scalar();
    }

    std::optional<double> number(const YAML::Node& n, const std::string& what, double low,
                                 double high) {
        const auto t = n.IsScalar() ? std::optional(n.Scalar()) : std::nullopt;
        double v = 0;
        if (t) {
            try {
                size_t used = 0;
                v = std::stod(*t, &used);
                if (used != t->size() || !std::isfinite(v)) {
                    v = NAN;
                }
            } catch (const std::exception&) {
                v = NAN;
            }
        }
        if (!t || std::isnan(v) || v < low || v > high) {
            error(at(n), what + ": expected a number from " + trimmed(low) + " to " +
                             trimmed(high) + (t ? ", found '" + *t + "'" : ""));
            return std::nullopt;
        }
        return v;
    }

    std::optional<bool> boolean(const YAML::Node& n, const std::string& what) {
        if (n.IsScalar()) {
            const std::string& s = n.Scalar();
            if (s == "true" || s == "yes" || s == "sim") {
                return true;
            }
            if (s == "false" || s == "no" || s == "não" || s == "nao") {
                return false;
            }
        }
        error(at(n), what + ": expected true or false" +
                         (n.IsScalar() ? ", found '" + n.Scalar() + "'" : ""));
        return std::nullopt;
    }

    // A text or a list of texts (alternatives said in turn).
    Speech speech(const YAML::Node& n, const std::string& what) {
        Speech s;
        const auto add = [&](const YAML::Node& item) {
            if (const auto t = text(item, what)) {
                s.alternatives.push_back(*t);
                s.at.push_back(at(item));
                s.lines.push_back(linesOf(item, *t));
            }
        };
        if (n.IsSequence()) {
            if (n.size() > kMaxAlternatives) {
                error(at(n), what + ": " + std::to_string(n.size()) + " sentences, more than " +
                                 std::to_string(kMaxAlternatives) + " said in turn");
                return s;
            }
            for (const auto& item : n) {
                add(item);
            }
            if (n.size() == 0) {
                error(at(n), what + ": an empty list; give at least one sentence");
            }
        } else {
            add(n);
        }
        return s;
    }

    // A node's or a slot's name reaches the operator's log and the screenshots' file names:
    // lower-case letters, digits and _ only.
    bool name(const YAML::Node& n, const std::string& value, const std::string& what) {
        const bool plain = !value.empty() && value.size() <= kMaxNameCharacters &&
                           std::all_of(value.begin(), value.end(), [](char c) {
                               return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                           });
        if (!plain) {
            error(at(n), what + " " + core::text::echoed(value, kMaxNameCharacters) +
                             ": expected a name of 1 to " + std::to_string(kMaxNameCharacters) +
                             " lower-case letters a-z, digits and _");
        }
        return plain;
    }

    Timeouts timeouts(const YAML::Node& n, Timeouts t) {
        for (const auto& [key, value] :
             entries(n, {"reprompt_s", "more_time_s", "reset_s", "handoff_s"}, "timeouts")) {
            if (const auto v = number(value, key, 3, 3600)) {
                (key == "reprompt_s"    ? t.reprompt
                 : key == "more_time_s" ? t.moreTime
                 : key == "reset_s"     ? t.reset
                                        : t.handoff) = core::Seconds(*v);
            }
        }
        return t;
    }

    const std::string& file() const { return file_; }

    // The keys that unknown keys probably meant, since the caller last emptied it.
    std::set<std::string> meant;

  private:
    static std::string trimmed(double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') {
            s.pop_back();
        }
        return s;
    }

    // Where the lines of the text at `n` begin in the source: a quoted or plain scalar on its
    // line, or a block scalar's (`>-`, `|`) lines below its indicator, indentation left out.
    std::vector<std::pair<size_t, Position>> linesOf(const YAML::Node& n,
                                                     const std::string& value) const {
        const Position p = at(n);
        std::vector<std::pair<size_t, Position>> out;
        if (source_ == nullptr) {
            return out;
        }
        std::vector<std::string> lines;
        size_t from = 0;
        for (size_t nl; (nl = source_->find('\n', from)) != std::string::npos; from = nl + 1) {
            lines.push_back(source_->substr(from, nl - from));
        }
        lines.push_back(source_->substr(from));
        if (p.line < 1 || static_cast<size_t>(p.line) > lines.size()) {
            return out;
        }
        const std::string& first = lines[static_cast<size_t>(p.line - 1)];
        const char c = static_cast<size_t>(p.column - 1) < first.size() ? first[p.column - 1] : 0;
        if (c != '>' && c != '|') {
            out.push_back({0, {p.file, p.line, p.column + (c == '"' || c == '\'' ? 1 : 0)}});
            return out;
        }
        size_t offset = 0;
        for (size_t l = static_cast<size_t>(p.line); l < lines.size() && offset <= value.size();
             ++l) {
            const size_t indent = lines[l].find_first_not_of(' ');
            if (indent == std::string::npos) {
                offset += 1;  // a blank line of the block
                continue;
            }
            if (!out.empty() && indent < static_cast<size_t>(out.front().second.column - 1)) {
                break;  // the block ended
            }
            out.push_back(
                {offset, {p.file, static_cast<int>(l) + 1, static_cast<int>(indent) + 1}});
            offset += lines[l].size() - indent + 1;
        }
        return out;
    }

    std::string file_;
    std::vector<Diagnostic>& out_;
    const std::string* source_ = nullptr;
};

Node readNode(Reader& r, const YAML::Node& nameKey, const YAML::Node& n, const Timeouts& defaults);
// The data file's `services:` (host_data_reader.cpp).
void readServices(Reader& r, const YAML::Node& n, Script& script);
// The script's `lists:`.
void readLists(Reader& r, const YAML::Node& n, Script& script);

}  // namespace rosto::dialogue::yaml
