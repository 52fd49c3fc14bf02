#include "rosto/dialogue/mood.hpp"

#include <array>
#include <utility>

#include "rosto/dialogue/reply.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue {

namespace {

// In the order of the enum.
constexpr std::array<std::pair<Mood, const char*>, 4> kNames = {{{Mood::Neutral, "neutral"},
                                                                 {Mood::Smile, "smile"},
                                                                 {Mood::Attentive, "attentive"},
                                                                 {Mood::Concern, "concern"}}};

// Whether a call's outcome other than ok leads to `name`.
bool onAnErrorWay(const Script& script, const std::string& name) {
    for (const Node& n : script.nodes) {
        for (const auto& [outcome, target] : n.on) {
            if (outcome != "ok" && target == name) {
                return true;
            }
        }
    }
    return false;
}

}  // namespace

std::optional<Mood> moodNamed(std::string_view name) {
    for (const auto& [mood, written] : kNames) {
        if (name == written) {
            return mood;
        }
    }
    return std::nullopt;
}

const char* nameOf(Mood mood) {
    return kNames[static_cast<size_t>(mood)].second;
}

const char* moodNames() {
    return "neutral, smile, attentive or concern";
}

Mood moodOf(const Script& script, const Reply& reply) {
    if (reply.screen == Reply::Screen::Welcome) {
        return Mood::Smile;
    }
    const Node* node = script.find(reply.node);
    if (node != nullptr && node->mood) {
        return *node->mood;
    }
    if (reply.screen == Reply::Screen::Handoff ||
        (node != nullptr && onAnErrorWay(script, node->name))) {
        return Mood::Concern;
    }
    if (node != nullptr && (node->end || node->name == script.start)) {
        return Mood::Smile;  // the goodbye, and the greeting that opens a session
    }
    if (reply.screen == Reply::Screen::Menu || reply.screen == Reply::Screen::Input) {
        return Mood::Attentive;
    }
    return Mood::Neutral;
}

}  // namespace rosto::dialogue
