#include "rosto/dialogue/dot.hpp"

#include <sstream>

#include "rosto/core/utf8.hpp"

namespace rosto::dialogue {

namespace {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        if (c == '\n') {
            out += "\\n";  // a line break inside a Graphviz label
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// The first words of a sentence, cut at a word boundary.
std::string shortened(const std::string& s, size_t most) {
    if (s.size() <= most) {
        return s;
    }
    size_t cut = s.rfind(' ', most);
    if (cut == std::string::npos || cut < most / 2) {
        cut = most;
    }
    cut = core::utf8::startOfCodePoint(s, cut);  // never inside a UTF-8 sequence
    return s.substr(0, cut) + " …";
}

}  // namespace

std::string toDot(const Script& script) {
    std::ostringstream dot;
    dot << "digraph dialogue {\n"
        << "  label=" << quoted(script.service.empty() ? script.file : script.service) << ";\n"
        << "  rankdir=TB;\n  node [shape=box, style=rounded, fontname=\"DejaVu Sans\"];\n"
        << "  edge [fontname=\"DejaVu Sans\", fontsize=10];\n"
        << "  welcome [label=\"tela de boas-vindas\", shape=oval];\n"
        << "  welcome -> " << quoted(script.start) << " [label=\"toque\"];\n";
    bool failsToAPerson = false;
    for (const auto& n : script.nodes) {
        std::string label = n.name;
        if (!n.say.empty()) {
            label += "\n" + shortened(n.say.alternatives.front(), 40);
        }
        if (n.ask) {
            label += "\n[" + n.ask->slot + (n.ask->secret ? ", secreto" : "") + "]";
        }
        dot << "  " << quoted(n.name) << " [label=" << quoted(label)
            << (n.handoff ? ", style=\"rounded,filled\", fillcolor=\"#fde2c8\""
                : n.end   ? ", style=\"rounded,filled\", fillcolor=\"#d8ecd8\""
                          : "")
            << "];\n";
        for (const auto& o : n.options) {
            dot << "  " << quoted(n.name) << " -> " << quoted(o.next)
                << " [label=" << quoted(o.key + " " + o.label) << "];\n";
        }
        if (!n.next.empty()) {
            dot << "  " << quoted(n.name) << " -> " << quoted(n.next) << ";\n";
        }
        // each answer of the host (or device) its way; without an error way of its own, a call
        // that fails hands the customer to a person
        for (const auto& [outcome, target] : n.on) {
            dot << "  " << quoted(n.name) << " -> " << quoted(target)
                << " [label=" << quoted(outcome) << ", color=\"#1f5fa8\"];\n";
        }
        if (n.branch) {  // a branch on a value: each case, then any other value
            for (const auto& [value, target] : n.branch->cases) {
                dot << "  " << quoted(n.name) << " -> " << quoted(target)
                    << " [label=" << quoted(n.branch->slot + " = " + value)
                    << ", color=\"#7a3fa0\"];\n";
            }
            dot << "  " << quoted(n.name) << " -> " << quoted(n.branch->otherwise)
                << " [label=" << quoted(n.branch->slot + ": outro")
                << ", color=\"#7a3fa0\", style=dashed];\n";
        }
        if (n.call && !n.on.count("error")) {
            failsToAPerson = true;
            dot << "  " << quoted(n.name)
                << " -> call_failed [style=dashed, color=gray60, label=\"erro\"];\n";
        }
        // wrong answers, when the escalating prompts are used up (silence never goes there)
        if (n.ask || !n.options.empty()) {
            const std::string fallback = n.fail.empty() ? script.start : n.fail;
            dot << "  " << quoted(n.name) << " -> " << quoted(fallback)
                << " [style=dashed, color=gray40, label=\"respostas erradas\"];\n";
        }
        if (n.end) {
            dot << "  " << quoted(n.name) << " -> welcome [style=dotted];\n";
        }
    }
    if (failsToAPerson) {
        dot << "  call_failed [label=\"falha na consulta:\\natendente\", shape=oval, "
               "style=dashed, color=gray60];\n";
    }
    dot << "}\n";
    return dot.str();
}

}  // namespace rosto::dialogue
