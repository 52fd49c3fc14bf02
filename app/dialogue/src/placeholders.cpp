#include "rosto/dialogue/placeholders.hpp"

namespace rosto::dialogue {

PlaceholderScan scanPlaceholders(const std::string& text) {
    PlaceholderScan scan;
    size_t i = 0;
    while ((i = text.find_first_of("{}", i)) != std::string::npos) {
        if (text[i] == '}') {
            scan.problem = "a '}' without its '{'";
            return scan;
        }
        const size_t close = text.find('}', i);
        if (close == std::string::npos) {
            scan.problem = "a '{' without its '}'";
            return scan;
        }
        Placeholder p;
        p.offset = i;
        p.length = close - i + 1;
        const std::string inside = text.substr(i + 1, close - i - 1);
        const size_t colon = inside.find(':');
        p.name = inside.substr(0, colon);
        for (const char c : p.name) {
            if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) {
                scan.problem = "'{" + inside + "}': a name is lower-case letters, digits and _";
                return scan;
            }
        }
        if (p.name.empty()) {
            scan.problem = "'{" + inside + "}': no name";
            return scan;
        }
        if (colon != std::string::npos) {
            p.formatText = inside.substr(colon + 1);
            const auto format = formatNamed(p.formatText);
            if (!format) {
                scan.problem = "'{" + inside + "}': unknown format '" + p.formatText +
                               "' (money, date, time, digits or ordinal)";
                return scan;
            }
            p.format = *format;
        }
        scan.found.push_back(p);
        i = close + 1;
    }
    return scan;
}

}  // namespace rosto::dialogue
