#include "rosto/espeak/voice_settings.hpp"

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::espeak {

VoiceSettings parseVoiceSettings(std::string_view content, const std::string& name) {
    VoiceSettings settings;
    for (const auto& setting : core::text::settingLines(content, name)) {
        const std::string& key = setting.key;
        const std::string& value = setting.value;
        if (key == "voice") {
            if (value != "pt-br") {
                throw core::InputError(
                    name, setting.line,
                    "voice: only 'pt-br' (Brazilian Portuguese) is supported, found '" + value +
                        "' ('pt' is European Portuguese)");
            }
            settings.voice = value;
        } else if (key == "variant") {
            if (!synth::isVoiceVariantName(value)) {
                throw core::InputError(name, setting.line,
                                       "variant: expected an eSpeak NG voice variant such as f3 "
                                       "(letters, digits, _ or -), found '" +
                                           value + "'");
            }
            settings.variant = value;
        } else if (key == "rate") {
            settings.rateWpm = core::text::wholeNumberSetting(setting, 80, 450, name);
        } else if (key == "pitch") {
            settings.pitch = core::text::wholeNumberSetting(setting, 0, 100, name);
        } else if (key == "volume") {
            settings.volume = core::text::wholeNumberSetting(setting, 0, 200, name);
        } else {
            throw core::InputError(
                name, setting.line,
                "unknown setting '" + key + "'; expected voice, variant, rate, pitch or volume");
        }
    }
    return settings;
}

}  // namespace rosto::espeak
