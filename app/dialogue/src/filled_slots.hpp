#pragma once

// Which slots are filled on every path into each node of a script: a must-analysis over the
// dialogue's graph, one bit per slot and node, so that checking a script costs its nodes times
// the slots it speaks of in bits (a 1 MiB script: a few MB), not a set of names copied into
// every node.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rosto::dialogue {

class FilledSlots {
  public:
    // One way out of a node: the node it leads to, and the slots taken on the way.
    struct Way {
        size_t target;
        std::vector<std::string> fills;
    };
    // `ways[i]`: the ways out of node i; the dialogue starts at `start` with nothing filled
    // (and so does every way back to it); `asked`: the slots whose filling is asked about.
    FilledSlots(const std::vector<std::vector<Way>>& ways, size_t start,
                const std::set<std::string>& asked);

    // Whether `slot` is filled on every path from the start into `node`; true for a node
    // nothing leads to (it is reported as unreachable instead) and false for a slot not asked.
    bool onEveryPathTo(size_t node, const std::string& slot) const;

  private:
    std::map<std::string, size_t> bitOf_;
    size_t words_ = 0;
    std::vector<std::uint64_t> in_;  // node i's bits at [i * words_, (i + 1) * words_)
};

}  // namespace rosto::dialogue
