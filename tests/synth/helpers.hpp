#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::test {

inline std::string shippedTablesPath() {
    return std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes";
}

inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The tables shipped in config/, loaded once per test binary.
inline const synth::PhoneticTables& shippedTables() {
    static const synth::PhoneticTables tables = synth::PhoneticTables::load(shippedTablesPath());
    return tables;
}

// "p a ɾ t i" → a transcription of those phones, 100 ms each.
inline synth::Transcription phonesOf(const std::string& spaced) {
    synth::Transcription t;
    t.source = "test";
    std::istringstream in(spaced);
    std::string symbol;
    double clock = 0;
    int line = 1;
    while (in >> symbol) {
        t.phones.push_back({symbol, clock, 100, line++});
        clock += 100;
    }
    return t;
}

struct Row {
    std::string viseme;
    std::string context;  // "LR" letters for consonants, "" otherwise
    std::string rule;
};

inline std::vector<Row> rowsOf(const std::string& spaced) {
    const auto& tables = shippedTables();
    const synth::VisemeTrack track = synth::buildVisemeTrack(phonesOf(spaced), tables);
    std::vector<Row> rows;
    for (const auto& pv : track.phones) {
        Row r{tables.visemes()[pv.viseme].name, "", synth::contextRuleName(pv.context.rule)};
        if (tables.groupOf(pv.phone).kind == synth::SegmentKind::Consonant) {
            r.context = {synth::contextClassLetter(pv.context.left),
                         synth::contextClassLetter(pv.context.right)};
        }
        rows.push_back(r);
    }
    return rows;
}

inline std::vector<std::string> visemesOf(const std::string& spaced) {
    std::vector<std::string> out;
    for (const auto& r : rowsOf(spaced)) {
        out.push_back(r.viseme);
    }
    return out;
}

}  // namespace rosto::test
