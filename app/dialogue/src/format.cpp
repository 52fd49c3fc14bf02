#include "rosto/dialogue/format.hpp"

#include <algorithm>
#include <ctime>
#include <map>

#include "rosto/core/text.hpp"

namespace rosto::dialogue {

namespace {

// "1234567" → "1.234.567"
std::string grouped(std::string_view digits) {
    std::string out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) {
            out += '.';
        }
        out += digits[i];
    }
    return out;
}

bool realDate(int year, int month, int day) {
    static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (month < 1 || month > 12 || day < 1 || year < 1900 || year > 2200) {
        return false;
    }
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    return day <= kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

}  // namespace

std::optional<Format> formatNamed(std::string_view name) {
    static const std::map<std::string_view, Format> formats = {{"money", Format::Money},
                                                               {"date", Format::Date},
                                                               {"time", Format::Time},
                                                               {"digits", Format::Digits},
                                                               {"ordinal", Format::Ordinal}};
    const auto it = formats.find(name);
    return it == formats.end() ? std::nullopt : std::optional(it->second);
}

const char* formatName(Format format) {
    switch (format) {
        case Format::Money:
            return "money";
        case Format::Date:
            return "date";
        case Format::Time:
            return "time";
        case Format::Digits:
            return "digits";
        case Format::Ordinal:
            return "ordinal";
        case Format::Plain:
            break;
    }
    return "plain";
}

std::optional<std::string> formatValue(Format format, const std::string& value) {
    switch (format) {
        case Format::Plain:
            return value;
        case Format::Money: {
            // 1234.56, 1234.5 or 1234 (a point before the cents, as data files write numbers)
            std::string_view v = value;
            const bool negative = !v.empty() && v[0] == '-';
            if (negative) {
                v.remove_prefix(1);
            }
            const auto point = v.find('.');
            const std::string_view whole = v.substr(0, point);
            std::string cents =
                point == std::string_view::npos ? "" : std::string(v.substr(point + 1));
            if (!core::text::isDigits(whole) || whole.size() > 12 ||
                (point != std::string_view::npos &&
                 (!core::text::isDigits(cents) || cents.size() > 2))) {
                return std::nullopt;
            }
            cents.resize(2, '0');
            const size_t nonZero = std::min(whole.find_first_not_of('0'), whole.size() - 1);
            return std::string(negative ? "-" : "") + "R$ " + grouped(whole.substr(nonZero)) + "," +
                   cents;
        }
        case Format::Date: {
            if (value.size() == 10 && value[4] == '-' && value[7] == '-' &&
                core::text::isDigits(value.substr(0, 4)) &&
                core::text::isDigits(value.substr(5, 2)) &&
                core::text::isDigits(value.substr(8, 2))) {
                const int y = std::stoi(value.substr(0, 4));
                const int m = std::stoi(value.substr(5, 2));
                const int d = std::stoi(value.substr(8, 2));
                if (realDate(y, m, d)) {
                    return value.substr(8, 2) + "/" + value.substr(5, 2) + "/" + value.substr(0, 4);
                }
            }
            if (core::text::isDigits(value) && value.size() <= 2 && std::stoi(value) >= 1 &&
                std::stoi(value) <= 31) {
                return "dia " + std::to_string(std::stoi(value));
            }
            return std::nullopt;
        }
        case Format::Time: {
            if (value.size() == 5 && value[2] == ':' && core::text::isDigits(value.substr(0, 2)) &&
                core::text::isDigits(value.substr(3, 2))) {
                const int h = std::stoi(value.substr(0, 2));
                const int m = std::stoi(value.substr(3, 2));
                if (h < 24 && m < 60) {
                    return std::to_string(h) + "h" + (m == 0 ? "" : value.substr(3, 2));
                }
            }
            return std::nullopt;
        }
        case Format::Digits: {
            std::string out;
            for (const char c : value) {
                if (c == '.' || c == '-' || c == ' ') {
                    continue;  // grouping marks of a written number
                }
                if (!((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z'))) {
                    return std::nullopt;
                }
                out += out.empty() ? "" : " ";
                out += c;
            }
            return out.empty() ? std::nullopt : std::optional(out);
        }
        case Format::Ordinal:
            if (core::text::isDigits(value) && value.size() <= 4 && std::stoi(value) >= 1) {
                return std::to_string(std::stoi(value)) + "º";
            }
            return std::nullopt;
    }
    return std::nullopt;
}

std::string greetingAt(int hour) {
    if (hour >= 5 && hour < 12) {
        return "Bom dia";
    }
    if (hour >= 12 && hour < 18) {
        return "Boa tarde";
    }
    return "Boa noite";
}

int terminalHour() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    return local.tm_hour;
}

bool isValidCpf(std::string_view text) {
    std::string digits;
    for (const char c : text) {
        if (c >= '0' && c <= '9') {
            digits += c;
        } else if (c != '.' && c != '-' && c != ' ') {
            return false;
        }
    }
    if (digits.size() != 11 ||
        std::all_of(digits.begin(), digits.end(), [&](char c) { return c == digits[0]; })) {
        return false;
    }
    const auto check = [&](size_t count) {
        int sum = 0;
        for (size_t i = 0; i < count; ++i) {
            sum += (digits[i] - '0') * static_cast<int>(count + 1 - i);
        }
        const int r = sum * 10 % 11;
        return r == 10 ? 0 : r;
    };
    return check(9) == digits[9] - '0' && check(10) == digits[10] - '0';
}

}  // namespace rosto::dialogue
