#pragma once

// The largest scripts the checker is held to (docs/dialogue-scripts.md, "Limits"): just under
// kMaxScriptBytes, in the shapes that once cost it memory by nodes times slots.

#include <string>

#include "rosto/dialogue/script.hpp"

namespace rosto::test {

// A chain of `nodes` options nodes, each option setting `slotsPerNode` slots of 64-character
// names, each node saying the first slot its predecessor set.
inline std::string manySlotsScript(size_t nodes = 1600, size_t slotsPerNode = 7) {
    const auto slot = [](size_t node, size_t k) {
        std::string name = "s" + std::to_string(node) + "_" + std::to_string(k) + "_";
        return name + std::string(dialogue::kMaxNameCharacters - name.size(), 'x');
    };
    std::string yaml = "start: n0\nnodes:\n";
    for (size_t i = 0; i < nodes; ++i) {
        yaml += "  n" + std::to_string(i) + ":\n    say: \"" +
                (i == 0 ? std::string("Olá.") : "{" + slot(i - 1, 0) + "}") +
                "\"\n    options:\n      - { key: 1, label: \"Sim\", next: " +
                (i + 1 < nodes ? "n" + std::to_string(i + 1) : std::string("fim")) + ", set: {";
        for (size_t k = 0; k < slotsPerNode; ++k) {
            yaml += (k == 0 ? " " : ", ") + slot(i, k) + ": a";
        }
        yaml += " } }\n";
    }
    yaml += "  fim: { end: true, say: \"Até logo.\" }\n";
    return yaml;
}

// A chain of `nodes` ask nodes, each saying what the one before it was told.
inline std::string longAskChainScript(size_t nodes = dialogue::kMaxNodes - 1) {
    std::string yaml = "start: a0\nnodes:\n";
    for (size_t i = 0; i < nodes; ++i) {
        yaml +=
            "  a" + std::to_string(i) + ":\n    ask: { slot: v" + std::to_string(i) +
            ", kind: digits, length: 4 }\n    say: \"" +
            (i == 0 ? std::string("Digite.") : "Você digitou {v" + std::to_string(i - 1) + "}.") +
            "\"\n    next: " + (i + 1 < nodes ? "a" + std::to_string(i + 1) : std::string("fim")) +
            "\n";
    }
    yaml += "  fim: { end: true, say: \"Até logo, {v" + std::to_string(nodes - 1) + "}.\" }\n";
    return yaml;
}

}  // namespace rosto::test
