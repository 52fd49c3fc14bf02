#include "rosto/synth/presenter_voice.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <system_error>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/image_base.hpp"

namespace rosto::synth {

const char* const kVoiceExpected =
    "voice: expected 'voice VARIANT [pitch N]' (an eSpeak NG variant such as f3: letters, digits, "
    "_ or -; pitch 0 to 100)";

std::optional<PresenterVoice> parseVoiceFields(const std::vector<std::string_view>& fields) {
    const bool shape = fields.size() == 2 || (fields.size() == 4 && fields[2] == "pitch");
    const std::string variant = fields.size() > 1 ? std::string(fields[1]) : "";
    const bool named = isVoiceVariantName(variant);
    std::optional<int> pitch = -1;
    if (fields.size() == 4) {
        pitch = std::nullopt;
        int v = 0;
        const auto [end, ec] =
            std::from_chars(fields[3].data(), fields[3].data() + fields[3].size(), v);
        if (ec == std::errc() && end == fields[3].data() + fields[3].size() && v >= 0 && v <= 100) {
            pitch = v;
        }
    }
    if (!shape || !named || !pitch) {
        return std::nullopt;
    }
    return PresenterVoice{variant, *pitch};
}

bool isVoiceVariantName(std::string_view name) {
    return !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

PresenterVoice loadPresenterVoice(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw core::InputError(dir.string(), 0, "image base folder not found");
    }
    const auto manifestPath = dir / kManifestName;
    const std::string name = manifestPath.string();
    const std::string content = core::text::decodeTextFile(core::readFile(manifestPath), name);
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields[0] == "voice") {
            const auto voice = parseVoiceFields(fields);
            if (!voice) {
                throw core::InputError(name, line.number, kVoiceExpected);
            }
            return *voice;
        }
    }
    return {};
}

}  // namespace rosto::synth
