#include "rosto/kiosk/kiosk_config.hpp"

#include <set>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/kiosk/kiosk.hpp"

namespace rosto::kiosk {

KioskConfig parseKioskConfig(std::string_view content, const std::filesystem::path& file) {
    const std::string name = file.string();
    KioskConfig config;
    std::set<std::string> seen;
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields.size() != 2) {
            throw core::InputError(name, line.number, "expected 'KEY VALUE'");
        }
        const std::string key(fields[0]);
        const std::string value(fields[1]);
        if (!seen.insert(key).second) {
            throw core::InputError(name, line.number, key + ": given twice");
        }
        if (key == "script") {
            const std::filesystem::path script(value);
            config.script = script.is_absolute() ? script : file.parent_path() / script;
        } else if (key == "presenter") {
            config.presenter = value == "default" ? "" : value;
        } else if (key == "volume") {
            const auto v = core::text::parseDecimal(value);
            if (!v || *v < 1 || *v > kVolumeLevels || *v != static_cast<int>(*v)) {
                throw core::InputError(name, line.number,
                                       "volume: expected a whole number from 1 to " +
                                           std::to_string(kVolumeLevels) + ", found '" + value +
                                           "'");
            }
            config.volumeLevel = static_cast<int>(*v);
        } else {
            throw core::InputError(
                name, line.number,
                "unknown key '" + key + "'; expected script, presenter or volume");
        }
    }
    if (config.script.empty()) {
        throw core::InputError(name, 0, "no 'script FILE' line: which dialogue script to run?");
    }
    return config;
}

}  // namespace rosto::kiosk
