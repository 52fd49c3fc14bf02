#include "rosto/presenter/postures.hpp"

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"

namespace rosto::presenter {

std::vector<Posture> loadPostures(const std::filesystem::path& file,
                                  const synth::PhoneticTables& tables) {
    const std::string name = file.string();
    return parsePostures(core::text::decodeTextFile(core::readFile(name), name), name, tables);
}

std::vector<Posture> parsePostures(std::string_view content, const std::string& name,
                                   const synth::PhoneticTables& tables) {
    std::vector<Posture> postures(tables.visemes().size());
    std::vector<int> lineOf(tables.visemes().size(), 0);
    for (const auto& line : core::text::statementLines(content)) {
        const std::string_view body = line.text;
        const auto f = core::text::splitFields(body);
        if (f.size() != 9) {
            throw core::InputError(
                name, line.number,
                "expected 'VISEME JAW APERTURE WIDTH ROUND UPPER LOWER TIP TUCK' (9 "
                "fields), found " +
                    std::to_string(f.size()));
        }
        const auto id = tables.findViseme(f[0]);
        if (!id) {
            throw core::InputError(name, line.number, "unknown viseme '" + std::string(f[0]) + "'");
        }
        if (lineOf[*id] != 0) {
            throw core::InputError(name, line.number,
                                   "viseme '" + std::string(f[0]) + "' already given at line " +
                                       std::to_string(lineOf[*id]));
        }
        lineOf[*id] = line.number;
        static const char* kNames[] = {"jaw",   "aperture", "width", "round",
                                       "upper", "lower",    "tip",   "tuck"};
        double v[8];
        for (int k = 0; k < 8; ++k) {
            const auto value = core::text::parseDecimal(f[static_cast<size_t>(k) + 1]);
            const double high = k == 2 ? 1.5 : 1.0;
            const double low = k == 2 ? 0.5 : 0.0;
            if (!value || *value < low || *value > high) {
                throw core::InputError(name, line.number,
                                       std::string(kNames[k]) + ": expected a number from " +
                                           core::text::formatMs(low) + " to " +
                                           core::text::formatMs(high) + ", found '" +
                                           std::string(f[static_cast<size_t>(k) + 1]) + "'");
            }
            v[k] = *value;
        }
        postures[*id] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    }
    for (synth::VisemeId id = 0; id < static_cast<synth::VisemeId>(lineOf.size()); ++id) {
        if (lineOf[id] == 0) {
            throw core::InputError(name, 0,
                                   "no posture for viseme '" + tables.visemes()[id].name + "'");
        }
    }
    return postures;
}

}  // namespace rosto::presenter
