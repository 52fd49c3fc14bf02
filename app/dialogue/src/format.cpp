#include "rosto/dialogue/format.hpp"

#include <algorithm>
#include <ctime>
#include <iterator>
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
    static const std::map<std::string_view, Format> formats = {
        {"money", Format::Money}, {"date", Format::Date},     {"day_month", Format::DayMonth},
        {"time", Format::Time},   {"digits", Format::Digits}, {"ordinal", Format::Ordinal},
        {"count", Format::Count}, {"list", Format::List}};
    const auto it = formats.find(name);
    return it == formats.end() ? std::nullopt : std::optional(it->second);
}

const char* formatName(Format format) {
    switch (format) {
        case Format::Money:
            return "money";
        case Format::Date:
            return "date";
        case Format::DayMonth:
            return "day_month";
        case Format::Time:
            return "time";
        case Format::Digits:
            return "digits";
        case Format::Ordinal:
            return "ordinal";
        case Format::Count:
            return "count";
        case Format::List:
            return "list";
        case Format::Plain:
            break;
    }
    return "plain";
}

namespace {

// "1.234,56" → "1234.56", "6,45" → "6.45", "1.234" → "1234"; "1234.56" and "87.4" stay; nullopt
// for a grouping that is not in threes.
std::optional<std::string> plainMoney(const std::string& value) {
    const size_t comma = value.find(',');
    const std::string whole = value.substr(0, comma);
    const bool grouped = std::count(whole.begin(), whole.end(), '.') > 0 &&
                         (comma != std::string::npos || whole.size() - whole.rfind('.') == 4);
    std::string out;
    if (grouped) {
        size_t run = 0;
        for (size_t i = whole.size(); i-- > 0;) {
            if (whole[i] == '.') {
                if (run != 3) {
                    return std::nullopt;
                }
                run = 0;
                continue;
            }
            ++run;
        }
        std::copy_if(whole.begin(), whole.end(), std::back_inserter(out),
                     [](char c) { return c != '.'; });
    } else {
        out = whole;
    }
    if (comma != std::string::npos) {
        out += "." + value.substr(comma + 1);
    }
    return out;
}

// "8h", "22h45", "22:45", "8:05" → "08:05"
std::optional<std::string> plainTime(const std::string& value) {
    const size_t mark = value.find_first_of("h:");
    if (mark == std::string::npos || mark == 0 || mark > 2) {
        return std::nullopt;
    }
    const std::string hours = value.substr(0, mark);
    const std::string minutes = value.substr(mark + 1);
    if (!core::text::isDigits(hours) ||
        !(minutes.empty() ? value[mark] == 'h'
                          : minutes.size() == 2 && core::text::isDigits(minutes))) {
        return std::nullopt;
    }
    return std::string(hours.size() == 1 ? "0" : "") + hours + ":" +
           (minutes.empty() ? "00" : minutes);
}

// 1234.56, 1234.5 or 1234 (a point before the cents) → "R$ 1.234,56"
std::optional<std::string> moneyOf(std::string_view v) {
    const bool negative = !v.empty() && v[0] == '-';
    if (negative) {
        v.remove_prefix(1);
    }
    const auto point = v.find('.');
    const std::string_view whole = v.substr(0, point);
    std::string cents = point == std::string_view::npos ? "" : std::string(v.substr(point + 1));
    if (!core::text::isDigits(whole) || whole.size() > 12 ||
        (point != std::string_view::npos && (!core::text::isDigits(cents) || cents.size() > 2))) {
        return std::nullopt;
    }
    cents.resize(2, '0');
    const size_t nonZero = std::min(whole.find_first_not_of('0'), whole.size() - 1);
    return std::string(negative ? "-" : "") + "R$ " + grouped(whole.substr(nonZero)) + "," + cents;
}

}  // namespace

std::optional<long long> centavosOf(const std::string& money) {
    const auto plain = plainMoney(money);
    if (!plain || plain->empty() || plain->size() > 16) {
        return std::nullopt;
    }
    const size_t dot = plain->find('.');
    const std::string whole = plain->substr(0, dot);
    const std::string cents = dot == std::string::npos ? "" : plain->substr(dot + 1);
    const auto digitsOnly = [](const std::string& t) {
        return std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (whole.empty() || whole.size() > 11 || cents.size() > 2 || !digitsOnly(whole) ||
        !digitsOnly(cents) || (dot != std::string::npos && cents.empty())) {
        return std::nullopt;
    }
    return std::stoll(whole) * 100 +
           (cents.empty() ? 0 : std::stoll(cents) * (cents.size() == 1 ? 10 : 1));
}

std::string decimalOf(long long centavos) {
    const std::string cents = std::to_string(centavos % 100);
    return std::to_string(centavos / 100) + "." + (cents.size() == 1 ? "0" : "") + cents;
}

const char* acceptedForms(Format format) {
    switch (format) {
        case Format::Money:
            return "1234.56, 1.234,56, 6,45 or 500";
        case Format::Date:
            return "2026-12-20, 20/12/2026 or a day of the month, 20";
        case Format::DayMonth:
            return "2026-12-20 or 20/12/2026";
        case Format::Time:
            return "14:30, 14h30, 8h or 22h45";
        case Format::Digits:
            return "digits and capital letters, 123 or XK7P2Q";
        case Format::Ordinal:
        case Format::Count:
            return "a whole number, 3";
        case Format::List:
            return "a list a call receives";
        case Format::Plain:
            break;
    }
    return "any text";
}

std::optional<std::string> countOf(const std::string& count, const std::string& nouns) {
    const size_t slash = nouns.find('/');
    if (!core::text::isDigits(count) || count.size() > 9 || slash == std::string::npos) {
        return std::nullopt;
    }
    const long n = std::stol(count);
    return std::to_string(n) + " " + (n == 1 ? nouns.substr(0, slash) : nouns.substr(slash + 1));
}

std::optional<std::string> formatValue(Format format, const std::string& written) {
    std::string value = written;
    if (format == Format::Money) {
        value = plainMoney(written).value_or(written);
    } else if (format == Format::Time && written.size() != 5) {
        value = plainTime(written).value_or(written);
    } else if (format == Format::Time && written.find('h') != std::string::npos) {
        value = plainTime(written).value_or(written);
    } else if ((format == Format::Date || format == Format::DayMonth) && written.size() == 10 &&
               written[2] == '/' && written[5] == '/') {
        value = written.substr(6, 4) + "-" + written.substr(3, 2) + "-" + written.substr(0, 2);
    }
    switch (format) {
        case Format::Plain:
            return value;
        case Format::Count:
            return core::text::isDigits(value) && value.size() <= 9 ? std::optional(value)
                                                                    : std::nullopt;
        case Format::List:
            return std::nullopt;
        case Format::DayMonth: {
            const auto date = value.size() == 10 ? formatValue(Format::Date, value) : std::nullopt;
            return date ? std::optional(date->substr(0, 5)) : std::nullopt;
        }
        case Format::Money:
            return moneyOf(value);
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
