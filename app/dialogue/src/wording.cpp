#include "rosto/dialogue/wording.hpp"

#include <algorithm>
#include <array>
#include <set>
#include <utility>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"

namespace rosto::dialogue {

namespace {

constexpr std::string_view kValue = "{valor}";

struct Setting {
    int line;
    std::string key;
    std::string value;
};

using Field = std::string Wording::*;
const std::array<std::pair<std::string_view, Field>, 51> kKeys = {{
    {"invitation", &Wording::invitation},
    {"more_time", &Wording::moreTime},
    {"keep_typing", &Wording::keepTyping},
    {"goodbye", &Wording::goodbye},
    {"yes", &Wording::yes},
    {"no", &Wording::no},
    {"read_back", &Wording::readBack},
    {"a_number", &Wording::aNumber},
    {"ending_in", &Wording::endingIn},
    {"undisclosed", &Wording::undisclosed},
    {"day", &Wording::day},
    {"button_repeat", &Wording::repeat},
    {"button_volume_down", &Wording::volumeDown},
    {"button_volume_up", &Wording::volumeUp},
    {"button_lip_reading", &Wording::lipReading},
    {"button_lip_reading_on", &Wording::lipReadingOn},
    {"key_correct", &Wording::keyCorrect},
    {"key_cancel", &Wording::keyCancel},
    {"key_confirm", &Wording::keyConfirm},
    {"back_to_start", &Wording::backToStart},
    {"handoff_status", &Wording::handoffStatus},
    {"handoff_waiting", &Wording::handoffWaiting},
    {"expect_digits", &Wording::expectDigits},
    {"expect_range", &Wording::expectRange},
    {"expect_number", &Wording::expectNumber},
    {"expect_cpf", &Wording::expectCpf},
    {"expect_date", &Wording::expectDate},
    {"expect_day", &Wording::expectDay},
    {"expect_code", &Wording::expectCode},
    {"spoken_on", &Wording::spokenOn},
    {"spoken_off", &Wording::spokenOff},
    {"spoken_option", &Wording::spokenOption},
    {"spoken_numbers", &Wording::spokenNumbers},
    {"or", &Wording::orWord},
    {"spoken_entry", &Wording::spokenEntry},
    {"spoken_welcome", &Wording::spokenWelcome},
    {"spoken_offer", &Wording::spokenOffer},
    {"spoken_handoff", &Wording::spokenHandoff},
    {"spoken_help", &Wording::spokenHelp},
    {"curtain_on", &Wording::curtainOn},
    {"curtain_off", &Wording::curtainOff},
    {"call_wait", &Wording::callWait},
    {"call_failed", &Wording::callFailed},
    {"list_more", &Wording::listMore},
    {"spoken_lit", &Wording::spokenLit},
    {"spoken_choose", &Wording::spokenChoose},
    {"back", &Wording::back},
    {"call_no_cancel", &Wording::callNoCancel},
    {"list_empty", &Wording::listEmpty},
    {"expect_money", &Wording::expectMoney},
    {"expect_money_any", &Wording::expectMoneyAny},
}};

std::string keyList() {
    std::string list;
    for (const auto& [key, field] : kKeys) {
        list += (list.empty() ? "" : ", ") + std::string(key);
    }
    return list;
}

}  // namespace

std::string Wording::readBackOf(const std::string& value) const {
    std::string out = readBack;
    out.replace(out.find(kValue), kValue.size(), value);
    return out;
}

std::string Wording::filledIn(std::string text,
                              const std::vector<std::pair<std::string, std::string>>& values) {
    for (const auto& [name, value] : values) {
        const std::string placeholder = "{" + name + "}";
        for (size_t at = text.find(placeholder); at != std::string::npos;
             at = text.find(placeholder, at + value.size())) {
            text.replace(at, placeholder.size(), value);
        }
    }
    return text;
}

Wording parseWording(std::string_view content, const std::string& file, const Wording* shipped,
                     const core::WarningSink& warn) {
    if (const auto bad = core::text::findInvalidUtf8(content)) {
        throw core::InputError(file, 0, "not UTF-8 at byte " + std::to_string(*bad));
    }
    Wording w;
    std::set<std::string_view> seen;
    for (const auto& line : core::text::statementLines(content)) {
        // "KEY text": the key, then the text to the end of the line
        const size_t gap = line.text.find_first_of(" \t");
        const Setting setting{line.number, std::string(line.text.substr(0, gap)),
                              gap == std::string_view::npos
                                  ? std::string()
                                  : std::string(core::text::trim(line.text.substr(gap)))};
        const auto known = std::find_if(kKeys.begin(), kKeys.end(),
                                        [&](const auto& k) { return k.first == setting.key; });
        if (known == kKeys.end()) {
            throw core::InputError(
                file, setting.line,
                "unknown key '" + setting.key + "'; expected one of " + keyList());
        }
        if (!seen.insert(known->first).second) {
            throw core::InputError(file, setting.line, setting.key + ": given twice");
        }
        if (setting.value.empty()) {
            throw core::InputError(file, setting.line,
                                   setting.key + ": no text; the customer would see nothing");
        }
        if (known->second == &Wording::readBack) {
            const size_t at = setting.value.find(kValue);
            if (at == std::string::npos ||
                setting.value.find(kValue, at + 1) != std::string::npos) {
                throw core::InputError(file, setting.line,
                                       "read_back: expected {valor} once, where what was "
                                       "typed is said back");
            }
        }
        w.*(known->second) = setting.value;
    }
    for (const auto& [key, field] : kKeys) {
        if (seen.count(key)) {
            continue;
        }
        if (shipped == nullptr) {
            throw core::InputError(file, 0,
                                   "no '" + std::string(key) + "' line: every text is needed");
        }
        // an operator's copy from before this text existed: the shipped one, and a word of it
        w.*field = shipped->*field;
        if (warn) {
            warn(file + ": no '" + std::string(key) + "' line; the shipped text is used (\"" +
                 w.*field + "\")");
        }
    }
    return w;
}

Wording loadWording(const std::filesystem::path& file) {
    return parseWording(core::text::decodeTextFile(core::readFile(file), file.string()),
                        file.string());
}

Wording loadWording(const std::filesystem::path& file, const std::filesystem::path& shippedFile,
                    const core::WarningSink& warn) {
    std::error_code ec;
    if (std::filesystem::equivalent(file, shippedFile, ec)) {
        return loadWording(file);
    }
    const Wording shipped = loadWording(shippedFile);
    return parseWording(core::text::decodeTextFile(core::readFile(file), file.string()),
                        file.string(), &shipped, warn);
}

}  // namespace rosto::dialogue
