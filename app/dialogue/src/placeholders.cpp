#include "rosto/dialogue/placeholders.hpp"

#include <array>
#include <utility>

namespace rosto::dialogue {

std::string unaccented(const std::string& name) {
    static const std::array<std::pair<const char*, char>, 24> kLetters = {{
        {"á", 'a'}, {"à", 'a'}, {"â", 'a'}, {"ã", 'a'}, {"é", 'e'}, {"ê", 'e'},
        {"í", 'i'}, {"ó", 'o'}, {"ô", 'o'}, {"õ", 'o'}, {"ú", 'u'}, {"ü", 'u'},
        {"ç", 'c'}, {"Á", 'a'}, {"À", 'a'}, {"Â", 'a'}, {"Ã", 'a'}, {"É", 'e'},
        {"Ê", 'e'}, {"Í", 'i'}, {"Ó", 'o'}, {"Ô", 'o'}, {"Õ", 'o'}, {"Ç", 'c'},
    }};
    std::string out;
    for (size_t i = 0; i < name.size();) {
        bool replaced = false;
        for (const auto& [accented, plain] : kLetters) {
            const std::string_view a(accented);
            if (name.compare(i, a.size(), a) == 0) {
                out += plain;
                i += a.size();
                replaced = true;
                break;
            }
        }
        if (!replaced) {
            const char c = name[i++];
            out += c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
        }
    }
    return out;
}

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
                const std::string plain = unaccented(p.name);
                scan.problem =
                    "'{" + inside +
                    "}': a name is unaccented lower-case letters a-z, digits and _" +
                    (plain != p.name ? " — write {" + plain + inside.substr(p.name.size()) + "}"
                                     : "");
                return scan;
            }
        }
        if (p.name.empty()) {
            scan.problem = "'{" + inside + "}': no name";
            return scan;
        }
        if (colon != std::string::npos) {
            p.formatText = inside.substr(colon + 1);
            const size_t space = p.formatText.find(' ');
            if (space != std::string::npos) {
                p.argument = p.formatText.substr(space + 1);
                p.formatText.resize(space);
            }
            const auto format = formatNamed(p.formatText);
            if (!format) {
                scan.problem = "'{" + inside + "}': unknown format '" + p.formatText +
                               "' (money, date, day_month, time, digits, ordinal, count or list)";
                return scan;
            }
            p.format = *format;
            const size_t slash = p.argument.find('/');
            if (p.format == Format::Count &&
                (slash == std::string::npos || slash == 0 || slash + 1 == p.argument.size() ||
                 p.argument.find_first_of("/ ", slash + 1) != std::string::npos)) {
                scan.problem = "'{" + inside + "}': count needs the noun, singular/plural: {" +
                               p.name + ":count passagem/passagens}";
                return scan;
            }
            if (p.format != Format::Count && !p.argument.empty()) {
                scan.problem = "'{" + inside + "}': the format " + p.formatText +
                               " takes nothing after its name";
                return scan;
            }
        }
        scan.found.push_back(p);
        i = close + 1;
    }
    return scan;
}

}  // namespace rosto::dialogue
