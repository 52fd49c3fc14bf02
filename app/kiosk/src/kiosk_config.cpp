#include "rosto/kiosk/kiosk_config.hpp"

#include <set>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::kiosk {

KioskConfig parseKioskConfig(std::string_view content, const std::filesystem::path& file) {
    const std::string name = file.string();
    KioskConfig config;
    std::set<std::string> seen;
    for (const auto& setting : core::text::settingLines(content, name)) {
        const std::string& key = setting.key;
        if (!seen.insert(key).second) {
            throw core::InputError(name, setting.line, key + ": given twice");
        }
        if (key == "script") {
            const std::filesystem::path script(setting.value);
            config.script = script.is_absolute() ? script : file.parent_path() / script;
        } else if (key == "presenter") {
            config.presenter = setting.value == "default" ? "" : setting.value;
        } else if (key == "volume") {
            config.volumeLevel = core::text::wholeNumberSetting(setting, 1, kVolumeLevels, name);
        } else {
            throw core::InputError(
                name, setting.line,
                "unknown key '" + key + "'; expected script, presenter or volume");
        }
    }
    if (config.script.empty()) {
        throw core::InputError(name, 0, "no 'script FILE' line: which dialogue script to run?");
    }
    return config;
}

}  // namespace rosto::kiosk
