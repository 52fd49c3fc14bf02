#pragma once

#include <string>

#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue {

// The dialogue as a Graphviz graph, for an author to look at the flow (`dot -Tsvg`): a box per
// node with its first sentence, options as labelled edges, the way on after input or a message
// as plain edges, the fallback after the last re-prompt dashed.
std::string toDot(const Script& script);

}  // namespace rosto::dialogue
