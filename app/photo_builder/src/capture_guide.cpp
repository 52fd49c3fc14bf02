#include "rosto/photo_builder/capture_guide.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "html.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/synth/png_io.hpp"

namespace rosto::photo_builder {

namespace {

// How each consonant group is written between vowels (or before one, after a pause), and where
// the lips and tongue are when it is held.
struct Consonant {
    std::string sound;            // how the guide names it ("s", "ch")
    std::string letters;          // before a, u (and i, except where noted)
    std::string beforeI;          // before i where the spelling changes ("qu")
    std::string initial;          // after a pause, where it differs ("s" rather than "ss")
    std::string articulation;     // what the mouth does
    bool changesBeforeI = false;  // Brazilian "ti" is said "tchi": no example before i
};

const std::map<std::string, Consonant>& consonants() {
    static const std::map<std::string, Consonant> c = {
        {"p", {"p", "p", "", "", "lábios fechados"}},
        {"f", {"f", "f", "", "", "lábio de baixo encostado nos dentes de cima"}},
        {"t", {"t", "t", "", "", "ponta da língua atrás dos dentes de cima", true}},
        {"s", {"s", "ss", "", "s", "dentes quase fechados, o ar passando"}},
        {"l", {"l", "l", "", "", "ponta da língua no céu da boca, logo atrás dos dentes"}},
        {"ʃ", {"ch", "ch", "", "", "lábios um pouco projetados, dentes próximos"}},
        {"ʎ", {"lh", "lh", "", "", "meio da língua encostado no céu da boca"}},
        {"k", {"c", "c", "qu", "", "fundo da língua erguido, boca entreaberta"}},
        {"ɾ", {"r", "r", "", "", "uma batida rápida da ponta da língua"}},
    };
    return c;
}

std::string vowelOf(int contextColumn) {  // I A U
    return contextColumn == 0 ? "i" : contextColumn == 1 ? "a" : "u";
}

std::string lipsFor(int right) {
    return right == 0   ? "lábios estendidos para o i"
           : right == 1 ? "boca aberta para o a"
                        : "lábios arredondados para o u";
}

// A logatome for the context (left, right) of group `g`: "upu", "pu" after a pause.
std::string logatome(const Consonant& c, int left, int right) {
    std::string letters = right == 0 && !c.beforeI.empty() ? c.beforeI : c.letters;
    if (left == 0 && !c.initial.empty()) {
        letters = c.initial;
    }
    return (left == 0 ? "" : vowelOf(left - 1)) + letters + vowelOf(right);
}

const char* kInstructions[] = {
    "Uma foto por visema, 35 ao todo: base.jpg (rosto neutro, boca fechada, olhos abertos) e "
    "01.jpg a 34.jpg na ordem abaixo; e, para o apresentador piscar, olhos-fechados.jpg (rosto "
    "neutro, boca fechada, olhos fechados como numa piscada); se quiser, sorriso.jpg (um sorriso "
    "natural, lábios fechados, para o tamanho do sorriso do apresentador).",
    "Câmera na altura dos olhos, a cerca de 1,5 m, rosto de frente, enquadramento igual em todas "
    "as fotos (tripé; a pessoa sentada, cabeça apoiada se possível).",
    "Luz suave e uniforme dos dois lados do rosto, sem sombras fortes nem flash direto; a mesma "
    "luz e o mesmo balanço de branco em todas as fotos.",
    "Expressão neutra: só a boca muda. A pessoa diz a palavra devagar e para no som indicado; a "
    "foto é feita nesse instante.",
    "Consentimento: o rosto de uma pessoa é dado pessoal sensível (LGPD). Registre quem "
    "autorizou, quando e para qual uso antes da sessão.",
};

using CaptureWords = std::map<std::string, std::pair<std::string, std::string>>;

// The words file: viseme<TAB>word<TAB>what to hold, for the visemes that are not consonants in
// context. viseme -> word, hold.
CaptureWords readCaptureWords(const synth::PhoneticTables& tables,
                              const std::filesystem::path& wordsFile) {
    CaptureWords words;
    std::istringstream lines(core::readFile(wordsFile));
    int lineNumber = 0;
    for (std::string line; std::getline(lines, line);) {
        ++lineNumber;
        if (line.empty() || line[0] == ';') {
            continue;
        }
        std::vector<std::string> fields;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, '\t');) {
            fields.push_back(cell);
        }
        if (fields.size() != 3) {
            throw core::InputError(wordsFile.string(), lineNumber,
                                   "expected viseme<TAB>word<TAB>what to hold");
        }
        if (!tables.findViseme(fields[0])) {
            throw core::InputError(wordsFile.string(), lineNumber,
                                   "no viseme named '" + fields[0] + "' in the tables");
        }
        words[fields[0]] = {fields[1], fields[2]};
    }
    return words;
}

}  // namespace

std::vector<CaptureStep> captureGuide(const synth::PhoneticTables& tables,
                                      const std::filesystem::path& wordsFile) {
    const auto words = readCaptureWords(tables, wordsFile);
    std::vector<CaptureStep> steps;
    for (const auto& v : tables.visemes()) {
        CaptureStep step;
        step.index = v.index;
        step.viseme = v.name;
        if (v.visemeClass != synth::VisemeClass::Consonant) {
            const auto it = words.find(v.name);
            if (it == words.end()) {
                throw core::InputError(wordsFile.string(), 0,
                                       "no word for the viseme '" + v.name + "'");
            }
            step.word = it->second.first;
            step.hold = it->second.second;
            steps.push_back(step);
            continue;
        }
        // the context that selects it: vowels on both sides, the same one if possible
        const synth::VisemeId id = *tables.findViseme(v.name);
        for (const auto& g : tables.groups()) {
            const auto c = consonants().find(g.representative);
            if (g.kind != synth::SegmentKind::Consonant || c == consonants().end()) {
                continue;
            }
            int bestLeft = -1;
            int bestRight = -1;
            int bestScore = -1;
            for (int left = 0; left < 4; ++left) {
                for (int right = 0; right < 3; ++right) {
                    if (g.grid[static_cast<size_t>(left)][static_cast<size_t>(right)] != id ||
                        (right == 0 && c->second.changesBeforeI)) {
                        continue;
                    }
                    const int score = (left > 0 ? 2 : 0) + (left - 1 == right ? 1 : 0);
                    if (score > bestScore) {
                        bestScore = score;
                        bestLeft = left;
                        bestRight = right;
                    }
                }
            }
            if (bestScore < 0) {
                continue;
            }
            step.word = logatome(c->second, bestLeft, bestRight);
            const std::string before =
                bestLeft == 0 ? "depois de uma pausa" : "depois de " + vowelOf(bestLeft - 1);
            step.hold = "o " + c->second.sound + " de '" + step.word + "' (" + before +
                        ", antes de " + vowelOf(bestRight) + "): " + c->second.articulation + ", " +
                        lipsFor(bestRight);
        }
        if (step.word.empty()) {
            throw core::InputError("the phonetic tables select the viseme '" + v.name +
                                   "' in no context: the guide has no example for it");
        }
        steps.push_back(step);
    }
    return steps;
}

std::string captureGuideText(const std::vector<CaptureStep>& steps) {
    std::ostringstream out;
    out << "Sessão de fotos para um apresentador do Rosto\n\n";
    for (const char* line : kInstructions) {
        out << "- " << line << "\n";
    }
    out << "\nfoto\tvisema\tdiga\tsegure\n";
    for (const auto& s : steps) {
        char file[16];
        std::snprintf(file, sizeof file, "%02d.jpg", s.index);
        out << file << '\t' << s.viseme << '\t' << s.word << '\t' << s.hold << '\n';
    }
    return out.str();
}

std::string captureGuideHtml(const std::vector<CaptureStep>& steps,
                             const synth::ImageBase& example) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"pt-BR\"><head><meta charset=\"utf-8\">"
           "<title>Sessão de fotos — Rosto</title><style>"
           "body{font-family:sans-serif;margin:1.5cm;color:#111}"
           "table{border-collapse:collapse;width:100%}td,th{border:1px solid #999;padding:4px;"
           "vertical-align:middle}th{background:#eee}img{width:2.6cm;display:block}"
           "tr{page-break-inside:avoid}</style></head><body>\n"
           "<h1>Sessão de fotos para um apresentador</h1>\n<ul>\n";
    for (const char* line : kInstructions) {
        out << "<li>" << html::escape(line) << "</li>\n";
    }
    out << "</ul>\n<table><tr><th>foto</th><th>visema</th><th>diga</th><th>segure</th>"
           "<th>como fica</th></tr>\n";
    for (size_t i = 0; i < steps.size(); ++i) {  // steps are in the tables' order, as the mouths
        const CaptureStep& s = steps[i];
        char file[16];
        std::snprintf(file, sizeof file, "%02d.jpg", s.index);
        out << "<tr><td>" << file << "</td><td>&lt;" << html::escape(s.viseme) << "&gt;</td><td><b>"
            << html::escape(s.word) << "</b></td><td>" << html::escape(s.hold) << "</td><td>";
        if (i < example.mouths.size()) {
            // opaque: a key image's alpha may mark the mouth's opening, not transparency
            synth::RgbaImage mouth = example.mouths[i].image;
            mouth.makeOpaque();
            out << "<img alt=\"" << html::escape(s.viseme) << "\" src=\"data:image/png;base64,"
                << html::base64(synth::encodePng(mouth)) << "\">";
        }
        out << "</td></tr>\n";
    }
    out << "</table></body></html>\n";
    return out.str();
}

}  // namespace rosto::photo_builder
