#pragma once

// A node's mood: the face's expression while its screen is shown (issue 47). A node may say
// `mood:`; otherwise it follows from what the node does (moodOf).

#include <optional>
#include <string_view>

namespace rosto::dialogue {

struct Script;
struct Reply;

enum class Mood { Neutral, Smile, Attentive, Concern };

// The mood a script's name stands for (mood: smile), nullopt for an unknown name.
std::optional<Mood> moodNamed(std::string_view name);
const char* nameOf(Mood mood);
// "neutral, smile, attentive or concern": what a script may write, for its errors.
const char* moodNames();

// The mood of the screen `reply` shows: its node's own `mood:`, else a smile on the welcome
// screen, at the start node's greeting and at a goodbye (an end node), concern at a hand-off and
// on an error way (a node that a call's outcome other than ok leads to), attention while a
// question waits (options or an entry), neutral otherwise (a message, a call under way).
Mood moodOf(const Script& script, const Reply& reply);

}  // namespace rosto::dialogue
