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
const std::array<std::pair<std::string_view, Field>, 15> kKeys = {{
    {"invitation", &Wording::invitation},
    {"more_time", &Wording::moreTime},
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

Wording parseWording(std::string_view content, const std::string& file) {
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
        if (!seen.count(key)) {
            throw core::InputError(file, 0,
                                   "no '" + std::string(key) + "' line: every text is needed");
        }
    }
    return w;
}

Wording loadWording(const std::filesystem::path& file) {
    return parseWording(core::text::decodeTextFile(core::readFile(file), file.string()),
                        file.string());
}

}  // namespace rosto::dialogue
