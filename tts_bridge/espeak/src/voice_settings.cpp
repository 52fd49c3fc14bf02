#include "rosto/espeak/voice_settings.hpp"

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::espeak {

VoiceSettings parseVoiceSettings(std::string_view content, const std::string& name) {
    VoiceSettings settings;
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields.size() != 2) {
            throw core::InputError(name, line.number, "expected 'KEY VALUE'");
        }
        const std::string key(fields[0]);
        const std::string value(fields[1]);
        const auto number = [&](int low, int high) {
            const auto v = core::text::parseDecimal(value);
            if (!v || *v < low || *v > high || *v != static_cast<int>(*v)) {
                throw core::InputError(name, line.number,
                                       key + ": expected a whole number from " +
                                           std::to_string(low) + " to " + std::to_string(high) +
                                           ", found '" + value + "'");
            }
            return static_cast<int>(*v);
        };
        if (key == "voice") {
            if (value != "pt-br") {
                throw core::InputError(
                    name, line.number,
                    "voice: only 'pt-br' (Brazilian Portuguese) is supported, found '" + value +
                        "' ('pt' is European Portuguese)");
            }
            settings.voice = value;
        } else if (key == "variant") {
            if (!synth::isVoiceVariantName(value)) {
                throw core::InputError(name, line.number,
                                       "variant: expected an eSpeak NG voice variant such as f3 "
                                       "(letters, digits, _ or -), found '" +
                                           value + "'");
            }
            settings.variant = value;
        } else if (key == "rate") {
            settings.rateWpm = number(80, 450);
        } else if (key == "pitch") {
            settings.pitch = number(0, 100);
        } else if (key == "volume") {
            settings.volume = number(0, 200);
        } else {
            throw core::InputError(
                name, line.number,
                "unknown setting '" + key + "'; expected voice, variant, rate, pitch or volume");
        }
    }
    return settings;
}

}  // namespace rosto::espeak
