// What the customer typed or chose, checked against the question and kept as its slot holds it.

#include "input.hpp"

#include "rosto/core/text.hpp"
#include "rosto/dialogue/format.hpp"

namespace rosto::dialogue {

std::string onlyDigits(const std::string& s) {
    std::string d;
    for (const char c : s) {
        if (c >= '0' && c <= '9') {
            d += c;
        }
    }
    return d;
}

std::optional<bool> yesOrNo(const std::string& value) {
    const std::string v = core::text::lowerAscii(value);
    if (v == "1" || v == "sim" || v == "s") {
        return true;
    }
    if (v == "2" || v == "não" || v == "nao" || v == "n") {
        return false;
    }
    return std::nullopt;
}

// The value as kept in its slot, or nullopt when it does not fit the question.
std::optional<std::string> parseInput(const Ask& ask, const std::string& raw) {
    switch (ask.kind) {
        case InputKind::Digits: {
            if (!core::text::isDigits(raw) || raw.size() > 18 ||
                (ask.length > 0 && raw.size() != static_cast<size_t>(ask.length))) {
                return std::nullopt;
            }
            const long long v = std::stoll(raw);
            if ((ask.min && v < *ask.min) || (ask.max && v > *ask.max)) {
                return std::nullopt;
            }
            return raw;
        }
        case InputKind::Money: {  // centavos, typed from the right: "3000" is R$ 30,00
            if (!core::text::isDigits(raw) || raw.size() > 11) {
                return std::nullopt;
            }
            const long long v = std::stoll(raw);
            if (v == 0 || (ask.min && v < *ask.min) || (ask.max && v > *ask.max)) {
                return std::nullopt;
            }
            return decimalOf(v);
        }
        case InputKind::Cpf:
            return isValidCpf(raw) ? std::optional(onlyDigits(raw)) : std::nullopt;
        case InputKind::Date: {
            const std::string d = onlyDigits(raw);
            if (d.size() != 8 || raw.size() > 10) {
                return std::nullopt;
            }
            const std::string iso = d.substr(4, 4) + "-" + d.substr(2, 2) + "-" + d.substr(0, 2);
            return formatValue(Format::Date, iso) ? std::optional(iso) : std::nullopt;
        }
        case InputKind::DayOfMonth: {
            if (!core::text::isDigits(raw) || raw.size() > 2 || std::stoi(raw) < 1 ||
                std::stoi(raw) > 31) {
                return std::nullopt;
            }
            return std::to_string(std::stoi(raw));
        }
        case InputKind::YesNo: {
            const auto yes = yesOrNo(raw);
            return yes ? std::optional<std::string>(*yes ? "sim" : "não") : std::nullopt;
        }
        case InputKind::Code: {
            std::string code;
            for (const char c : raw) {
                if ((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z')) {
                    code += c;
                } else if (c >= 'a' && c <= 'z') {
                    code += static_cast<char>(c - 'a' + 'A');
                } else {
                    return std::nullopt;
                }
            }
            return static_cast<int>(code.size()) == ask.length ? std::optional(code) : std::nullopt;
        }
    }
    return std::nullopt;
}

}  // namespace rosto::dialogue
