#include "rosto/kiosk/kiosk_config.hpp"

#include <set>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::kiosk {

namespace {
// PATH_MAX: no setting is longer than the longest path
constexpr size_t kMaxSettingBytes = 4096;
}  // namespace

KioskConfig parseKioskConfig(std::string_view content, const std::filesystem::path& file) {
    const std::string name = file.string();
    KioskConfig config;
    config.file = file;
    std::set<std::string> seen;
    for (const auto& setting : core::text::settingLines(content, name)) {
        const std::string& key = setting.key;
        if (key.size() > kMaxSettingBytes || setting.value.size() > kMaxSettingBytes) {
            throw core::InputError(name, setting.line,
                                   core::text::echoed(key, 40) + ": a line of " +
                                       std::to_string(key.size() + setting.value.size()) +
                                       " bytes; a key or a value has at most " +
                                       std::to_string(kMaxSettingBytes) + " (a path's limit)");
        }
        if (!seen.insert(key).second) {
            throw core::InputError(name, setting.line, key + ": given twice");
        }
        config.lineOf[key] = setting.line;
        if (key == "script") {
            const std::filesystem::path script(setting.value);
            config.script = script.is_absolute() ? script : file.parent_path() / script;
        } else if (key == "presenter") {
            config.presenter = setting.value == "default" ? "" : setting.value;
        } else if (key == "volume") {
            config.volumeLevel = core::text::wholeNumberSetting(setting, 1, kVolumeLevels, name);
        } else if (key == "screen_inches") {
            config.screenInches = core::text::decimalSetting(setting, 7, 100, name);
        } else if (key == "spoken_navigation" || key == "key_click" || key == "head_motion" ||
                   key == "expressions") {
            if (setting.value != "on" && setting.value != "off") {
                throw core::InputError(name, setting.line,
                                       key + ": expected on or off, found '" + setting.value + "'");
            }
            (key == "key_click"     ? config.keyClick
             : key == "head_motion" ? config.headMotion
             : key == "expressions" ? config.expressions
                                    : config.spokenNavigation) = setting.value == "on";
        } else if (key == "host") {
            config.host = setting.value;
        } else if (key == "host_ca" && setting.value == "system") {
            config.hostSystemCa = true;
        } else if (key == "host_proxy") {
            config.hostProxy = setting.value;
        } else if (key == "host_ca" || key == "host_cert" || key == "host_key" ||
                   key == "metrics_file") {
            const std::filesystem::path path(setting.value);
            (key == "host_ca"     ? config.hostCa
             : key == "host_cert" ? config.hostCert
             : key == "host_key"  ? config.hostKey
                                  : config.metricsFile) =
                path.is_absolute() ? path : file.parent_path() / path;
        } else if (key == "terminal_id") {
            if (setting.value.size() > 64 ||
                setting.value.find_first_of(" \t\"\\") != std::string::npos) {
                throw core::InputError(name, setting.line,
                                       "terminal_id: expected a name of at most 64 characters "
                                       "without spaces or quotes");
            }
            config.terminalId = setting.value;
        } else {
            throw core::InputError(
                name, setting.line,
                "unknown key " + core::text::echoed(key, 40) +
                    "; expected script, presenter, volume, screen_inches, "
                    "spoken_navigation, key_click, head_motion, expressions, host, "
                    "host_ca, "
                    "host_cert, "
                    "host_key, host_proxy, terminal_id or metrics_file");
        }
    }
    if (config.script.empty()) {
        throw core::InputError(name, 0, "no 'script FILE' line: which dialogue script to run?");
    }
    return config;
}

}  // namespace rosto::kiosk
