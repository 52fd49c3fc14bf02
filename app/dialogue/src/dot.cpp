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
        if (n.ask || !n.options.empty()) {
            const std::string fallback = n.fail.empty() ? script.start : n.fail;
            dot << "  " << quoted(n.name) << " -> " << quoted(fallback)
                << " [style=dashed, color=gray40, label=\"sem resposta\"];\n";
        }
        if (n.end) {
            dot << "  " << quoted(n.name) << " -> welcome [style=dotted];\n";
        }
    }
    dot << "}\n";
    return dot.str();
}

}  // namespace rosto::dialogue
