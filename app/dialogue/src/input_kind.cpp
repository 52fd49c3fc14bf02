#include "rosto/dialogue/input_kind.hpp"

#include <array>

#include "input.hpp"
#include "rosto/dialogue/reply.hpp"
#include "rosto/dialogue/wording.hpp"

namespace rosto::dialogue {

namespace {

constexpr unsigned bit(Format f) {
    return 1u << static_cast<unsigned>(f);
}

using R = InputKindRow::ReadBack;

// In the order of the enum.
const std::array<InputKindRow, 7> kRows = {{
    {InputKind::Digits, "digits", 0, true, "", false, 1, R::OneByOne,
     bit(Format::Plain) | bit(Format::Money) | bit(Format::Digits) | bit(Format::Ordinal) |
         bit(Format::Count),
     nullptr, "{n} dígitos", "123456789012345678"},
    {InputKind::Cpf, "cpf", 11, false, "___.___.___-__", false, 11, R::ByMask,
     bit(Format::Plain) | bit(Format::Digits), &Wording::expectCpf, "CPF, 11 dígitos",
     "52998224725"},
    {InputKind::Date, "date", 8, false, "__/__/____", false, 8, R::AsDate,
     bit(Format::Plain) | bit(Format::Date) | bit(Format::DayMonth), &Wording::expectDate,
     "data, DDMMAAAA", "18122026"},
    {InputKind::DayOfMonth, "day", 2, false, "", false, 1, R::AsDay,
     bit(Format::Plain) | bit(Format::Date) | bit(Format::Ordinal) | bit(Format::Count),
     &Wording::expectDay, "dia do mês", "15"},
    {InputKind::YesNo, "yesno", 0, false, "", false, 1, R::AsIs, bit(Format::Plain), nullptr,
     "1 sim, 2 não", "1"},
    {InputKind::Code, "code", 0, true, "", true, 1, R::OneByOne,
     bit(Format::Plain) | bit(Format::Digits), &Wording::expectCode, "{n} letras e números",
     "XK7P2QAB"},
    {InputKind::Money, "money", 0, false, "", false, 1, R::AsMoney,
     bit(Format::Plain) | bit(Format::Money), nullptr, "valor em reais, centavos pela direita",
     "3000"},
}};

}  // namespace

const InputKindRow& rowOf(InputKind kind) {
    return kRows[static_cast<size_t>(kind)];
}

std::optional<InputKind> inputKindNamed(std::string_view name) {
    for (const auto& row : kRows) {
        if (name == row.name) {
            return row.kind;
        }
    }
    return std::nullopt;
}

const char* nameOf(InputKind kind) {
    return rowOf(kind).name;
}

bool formatFits(Format format, InputKind kind) {
    return (rowOf(kind).formats & bit(format)) != 0;
}

int placesOf(const InputRequest& input) {
    const InputKindRow& row = rowOf(input.kind);
    return row.lengthFromAsk ? input.length : row.places;
}

std::string maskOf(const InputRequest& input) {
    const InputKindRow& row = rowOf(input.kind);
    if (!row.lengthFromAsk) {
        return row.mask;
    }
    std::string mask;
    for (int i = 0; i < input.length; ++i) {
        mask += i == 0 ? "_" : " _";  // spaced, so the places can be counted
    }
    return mask;
}

std::string inMask(std::string_view mask, std::string_view value) {
    std::string out;
    size_t next = 0;
    for (size_t at = 0; at < mask.size() && next < value.size(); ++at) {
        out += mask[at] == '_' ? value[next++] : mask[at];
    }
    return out;
}

size_t shortestAnswerOf(const Ask& ask) {
    const InputKindRow& row = rowOf(ask.kind);
    if (row.lengthFromAsk && ask.length > 0) {
        return static_cast<size_t>(ask.length);
    }
    if ((ask.kind == InputKind::Digits || ask.kind == InputKind::Money) && ask.min) {
        return std::to_string(*ask.min).size();
    }
    return static_cast<size_t>(row.shortestAnswer);
}

std::string demoAnswerOf(const Ask& ask) {
    const InputKindRow& row = rowOf(ask.kind);
    if (row.lengthFromAsk && ask.length > 0) {
        return std::string(row.demoAnswer).substr(0, static_cast<size_t>(ask.length));
    }
    if (ask.kind == InputKind::Money) {  // whole reais within the range: "3000", R$ 30,00
        const long long low = ask.min.value_or(100);
        const long long high = ask.max.value_or(low + 10000);
        return std::to_string((low + (high - low) / 3) / 100 * 100 + 100);
    }
    if (ask.kind == InputKind::Digits) {
        // a number within the range, not at its edge
        const long long low = ask.min.value_or(1);
        const long long high = ask.max.value_or(low + 100);
        return std::to_string(low + (high - low) / 3);
    }
    return row.demoAnswer;
}

std::string demoValueOf(const Ask& ask) {
    const std::string typed = demoAnswerOf(ask);
    return parseInput(ask, typed).value_or(typed);
}

}  // namespace rosto::dialogue
