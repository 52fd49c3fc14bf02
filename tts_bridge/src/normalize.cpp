#include "rosto/tts/normalize.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <regex>

namespace rosto::tts {

namespace {

constexpr const char* kUnits[] = {"zero",  "um",   "dois", "três", "quatro",
                                  "cinco", "seis", "sete", "oito", "nove"};
constexpr const char* kTeens[] = {"dez",    "onze",      "doze",      "treze",   "quatorze",
                                  "quinze", "dezesseis", "dezessete", "dezoito", "dezenove"};
constexpr const char* kTens[] = {"",          "",         "vinte",   "trinta",  "quarenta",
                                 "cinquenta", "sessenta", "setenta", "oitenta", "noventa"};
constexpr const char* kHundreds[] = {
    "",           "cento",      "duzentos",   "trezentos",  "quatrocentos",
    "quinhentos", "seiscentos", "setecentos", "oitocentos", "novecentos"};
constexpr const char* kMonths[] = {"janeiro",  "fevereiro", "março",    "abril",
                                   "maio",     "junho",     "julho",    "agosto",
                                   "setembro", "outubro",   "novembro", "dezembro"};

std::string unit(int u, Gender g) {
    if (g == Gender::Feminine && (u == 1 || u == 2)) {
        return u == 1 ? "uma" : "duas";
    }
    return kUnits[u];
}

std::string below100(int n, Gender g) {
    if (n < 10) {
        return unit(n, g);
    }
    if (n < 20) {
        return kTeens[n - 10];
    }
    std::string s = kTens[n / 10];
    if (n % 10 != 0) {
        s += " e " + unit(n % 10, g);
    }
    return s;
}

std::string below1000(int n, Gender g) {
    if (n == 100) {
        return "cem";
    }
    std::string s;
    if (n >= 100) {
        s = kHundreds[n / 100];
        if (g == Gender::Feminine && n >= 200) {
            s.replace(s.size() - 2, 2, "as");  // duzentas, quinhentas; "cento" has no feminine
        }
    }
    if (n % 100 != 0) {
        s += (s.empty() ? "" : " e ") + below100(n % 100, g);
    }
    return s;
}

std::string spellDigits(std::string_view digits) {
    std::string s;
    for (const char c : digits) {
        if (c >= '0' && c <= '9') {
            s += (s.empty() ? "" : " ") + std::string(kUnits[c - '0']);
        }
    }
    return s;
}

std::string letterName(char c) {
    static constexpr const char* kLetters[] = {
        "á",    "bê", "cê",  "dê",  "é",      "efe", "gê",      "agá", "i",
        "jota", "cá", "ele", "eme", "ene",    "ó",   "pê",      "quê", "erre",
        "esse", "tê", "u",   "vê",  "dáblio", "xis", "ípsilon", "zê"};
    if (c >= 'A' && c <= 'Z') {
        return kLetters[c - 'A'];
    }
    if (c >= 'a' && c <= 'z') {
        return kLetters[c - 'a'];
    }
    if (c >= '0' && c <= '9') {
        return kUnits[c - '0'];
    }
    return "";
}

long long parseGrouped(const std::string& s) {
    long long v = 0;
    for (const char c : s) {
        if (c >= '0' && c <= '9') {
            v = v * 10 + (c - '0');
        }
    }
    return v;
}

size_t digitCount(const std::string& s) {
    return static_cast<size_t>(
        std::count_if(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }));
}

bool isWordByte(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u >= 0x80;
}

std::string lowerAscii(std::string s) {
    for (auto& c : s) {
        if (c >= 'A' && c <= 'Z') {
            c = static_cast<char>(c - 'A' + 'a');
        }
    }
    return s;
}

// The word after `pos` (skipping blanks), lower-cased, for gender agreement.
std::string nextWord(std::string_view text, size_t pos) {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) {
        ++pos;
    }
    size_t end = pos;
    while (end < text.size() && isWordByte(text[end]) && !(text[end] >= '0' && text[end] <= '9')) {
        ++end;
    }
    return lowerAscii(std::string(text.substr(pos, end - pos)));
}

bool endsWith(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Feminine nouns a kiosk counts, and the usual feminine endings with their common exceptions.
Gender genderOf(const std::string& noun) {
    static const std::vector<std::string> kFeminine = {
        "pessoa",   "pessoas",  "hora",     "horas",       "semana",       "semanas",  "vez",
        "vezes",    "parcela",  "parcelas", "passagem",    "passagens",    "mala",     "malas",
        "bagagem",  "bagagens", "consulta", "consultas",   "noite",        "noites",   "diária",
        "diárias",  "opção",    "opções",   "tentativa",   "tentativas",   "senha",    "senhas",
        "via",      "vias",     "conta",    "contas",      "cédula",       "cédulas",  "nota",
        "notas",    "moeda",    "moedas",   "prestação",   "prestações",   "poltrona", "poltronas",
        "fila",     "filas",    "porta",    "portas",      "sala",         "salas",    "unidade",
        "unidades", "criança",  "crianças", "mensalidade", "mensalidades", "libra",    "libras",
        "cadeira",  "cadeiras", "janela",   "janelas",     "guichê"};
    static const std::vector<std::string> kMasculine = {
        "dia",     "dias",     "mapa",     "mapas",     "problema", "problemas",
        "sistema", "sistemas", "programa", "programas", "guichê",   "guichês",
        "minuto",  "minutos",  "real",     "reais",     "telefone", "telefones"};
    if (std::find(kMasculine.begin(), kMasculine.end(), noun) != kMasculine.end()) {
        return Gender::Masculine;
    }
    if (std::find(kFeminine.begin(), kFeminine.end(), noun) != kFeminine.end()) {
        return Gender::Feminine;
    }
    for (const char* suffix : {"a", "as", "ção", "ções", "dade", "dades", "gem", "gens"}) {
        if (endsWith(noun, suffix) && noun.size() > 2) {
            return Gender::Feminine;
        }
    }
    return Gender::Masculine;
}

// Decimal part after the comma: leading zeros one by one, then the rest as a number.
std::string decimalPart(const std::string& digits) {
    std::string s;
    size_t i = 0;
    while (i + 1 < digits.size() && digits[i] == '0') {
        s += (s.empty() ? "" : " ") + std::string("zero");
        ++i;
    }
    if (digits.size() - i > 3) {
        return s + (s.empty() ? "" : " ") + spellDigits(digits.substr(i));
    }
    return s + (s.empty() ? "" : " ") + cardinal(parseGrouped(digits.substr(i)));
}

std::string numberWords(const std::string& integer, const std::string& decimals, Gender g) {
    if (digitCount(integer) > 12 ||
        (integer.size() > 1 && integer[0] == '0' && integer.find('.') == std::string::npos)) {
        return spellDigits(integer);  // beyond billions, or a code with leading zeros
    }
    std::string s = cardinal(parseGrouped(integer), decimals.empty() ? g : Gender::Masculine);
    if (!decimals.empty()) {
        s += " vírgula " + decimalPart(decimals);
    }
    return s;
}

bool exactMillions(long long n) {
    return n >= 1000000 && n % 1000000 == 0;
}

struct Rule {
    std::regex pattern;
    // Returns the replacement, or nullopt to let later rules try (e.g. an impossible date).
    std::function<std::optional<std::string>(const std::smatch&, std::string_view rest)> expand;
};

const std::vector<Rule>& rules() {
    static const std::string kNumber = R"((\d{1,3}(?:\.\d{3})+|\d+))";
    static const std::vector<Rule> r = {
        // money: R$ 1.234,56
        {std::regex(R"(R\$\s?)" + kNumber + R"((?:,(\d{1,2}))?)"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             const long long reais = parseGrouped(m[1]);
             std::string cents = m[2];
             if (cents.size() == 1) {
                 cents += '0';
             }
             const long long c = cents.empty() ? 0 : parseGrouped(cents);
             std::string s;
             if (reais > 0 || c == 0) {
                 s = cardinal(reais) + (exactMillions(reais) ? " de" : "") +
                     (reais == 1 ? " real" : " reais");
             }
             if (c > 0) {
                 s += (s.empty() ? "" : " e ") + cardinal(c) + (c == 1 ? " centavo" : " centavos");
             }
             return s;
         }},
        // CPF: 123.456.789-09, digit by digit in its groups
        {std::regex(R"((\d{3})\.(\d{3})\.(\d{3})-(\d{2}))"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             return spellDigits(m[1].str()) + ", " + spellDigits(m[2].str()) + ", " +
                    spellDigits(m[3].str()) + ", " + spellDigits(m[4].str());
         }},
        // phone: (11) 98765-4321
        {std::regex(R"((?:\((\d{2})\)\s?)?(\d{4,5})-(\d{4}))"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             std::string s = m[1].matched ? spellDigits(m[1].str()) + ", " : "";
             return s + spellDigits(m[2].str()) + ", " + spellDigits(m[3].str());
         }},
        // date: 13/12/2026, 13/12
        {std::regex(R"((\d{1,2})/(\d{1,2})(?:/(\d{4}|\d{2}))?)"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             const int day = std::stoi(m[1]);
             const int month = std::stoi(m[2]);
             if (day < 1 || day > 31 || month < 1 || month > 12) {
                 return std::nullopt;
             }
             std::string s =
                 (day == 1 ? std::string("primeiro") : cardinal(day)) + " de " + kMonths[month - 1];
             if (m[3].matched) {
                 long long year = std::stoll(m[3]);
                 if (m[3].length() == 2) {  // a kiosk's dates are near today: 00-69 → 20xx
                     year += year < 70 ? 2000 : 1900;
                 }
                 s += " de " + cardinal(year);
             }
             return s;
         }},
        // time: 14h30, 14h, 14:30
        {std::regex(R"((\d{1,2})(?:h(\d{2})?|:(\d{2})))"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             const int h = std::stoi(m[1]);
             const std::string minutes = m[2].matched ? m[2].str() : m[3].str();
             const int min = minutes.empty() ? 0 : std::stoi(minutes);
             if (h > 23 || min > 59) {
                 return std::nullopt;
             }
             std::string s =
                 cardinal(h, Gender::Feminine) + (h == 1 || h == 0 ? " hora" : " horas");
             if (min > 0) {
                 s += " e " + cardinal(min) + (min == 1 ? " minuto" : " minutos");
             }
             return s;
         }},
        // percentage: 15%, 2,5 %
        {std::regex(kNumber + R"((?:,(\d+))?\s?%)"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             return numberWords(m[1], m[2], Gender::Masculine) + " por cento";
         }},
        // ordinal: 1º, 2ª
        {std::regex(R"((\d{1,4})(º|ª))"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             return ordinal(std::stoi(m[1]), m[2] == "ª" ? Gender::Feminine : Gender::Masculine);
         }},
        // nº 5, n.º 5
        {std::regex(R"([nN]\.?º)"),
         [](const std::smatch&, std::string_view) -> std::optional<std::string> {
             return "número";
         }},
        // abbreviations
        {std::regex(R"((Sra|Srta|Sr|Dra|Dr|Av|av|Tel|tel)\.)"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             static const std::vector<std::pair<std::string, std::string>> kWords = {
                 {"Sra", "senhora"}, {"Srta", "senhorita"}, {"Sr", "senhor"},
                 {"Dra", "doutora"}, {"Dr", "doutor"},      {"Av", "avenida"},
                 {"av", "avenida"},  {"Tel", "telefone"},   {"tel", "telefone"}};
             for (const auto& [abbreviation, word] : kWords) {
                 if (m[1] == abbreviation) {
                     return word;
                 }
             }
             return std::nullopt;
         }},
        // flight and booking codes: LA3456, XK7P2Q (capitals and digits, both present)
        {std::regex(R"([A-Z0-9]{3,8})"),
         [](const std::smatch& m, std::string_view) -> std::optional<std::string> {
             const std::string code = m[0];
             const bool letters =
                 std::any_of(code.begin(), code.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
             const bool digits =
                 std::any_of(code.begin(), code.end(), [](char c) { return c >= '0' && c <= '9'; });
             if (!letters || !digits) {
                 return std::nullopt;
             }
             std::string s;
             for (const char c : code) {
                 s += (s.empty() ? "" : " ") + letterName(c);
             }
             return s;
         }},
        // plain numbers, with the gender of the noun that follows: 2 pessoas, 200 reais, 3,5
        {std::regex(R"((-?))" + kNumber + R"((?:,(\d+))?)"),
         [](const std::smatch& m, std::string_view rest) -> std::optional<std::string> {
             const Gender g = genderOf(nextWord(rest, 0));
             return std::string(m[1].length() > 0 ? "menos " : "") + numberWords(m[2], m[3], g);
         }},
    };
    return r;
}

}  // namespace

std::string cardinal(long long n, Gender gender) {
    if (n < 0) {
        return "menos " + cardinal(-n, gender);
    }
    if (n == 0) {
        return "zero";
    }
    if (n > 999999999999LL) {
        return spellDigits(std::to_string(n));
    }
    struct Group {
        int value;
        std::string words;
    };
    std::vector<Group> groups;
    const int billions = static_cast<int>(n / 1000000000);
    const int millions = static_cast<int>(n / 1000000 % 1000);
    const int thousands = static_cast<int>(n / 1000 % 1000);
    const int units = static_cast<int>(n % 1000);
    if (billions) {
        groups.push_back({billions, billions == 1
                                        ? "um bilhão"
                                        : below1000(billions, Gender::Masculine) + " bilhões"});
    }
    if (millions) {
        groups.push_back({millions, millions == 1
                                        ? "um milhão"
                                        : below1000(millions, Gender::Masculine) + " milhões"});
    }
    if (thousands) {
        groups.push_back(
            {thousands, thousands == 1 ? "mil" : below1000(thousands, gender) + " mil"});
    }
    if (units) {
        groups.push_back({units, below1000(units, gender)});
    }
    std::string s = groups[0].words;
    for (size_t i = 1; i < groups.size(); ++i) {
        // "mil e duzentos", "mil e cinquenta" but "mil duzentos e trinta": "e" before a last
        // group that is below a hundred or a round hundred.
        const bool last = i + 1 == groups.size();
        const int v = groups[i].value;
        s += (last && (v < 100 || v % 100 == 0)) ? " e " : " ";
        s += groups[i].words;
    }
    return s;
}

std::string ordinal(int n, Gender gender) {
    static constexpr const char* kUnitsOrd[] = {"",       "primeiro", "segundo", "terceiro",
                                                "quarto", "quinto",   "sexto",   "sétimo",
                                                "oitavo", "nono"};
    static constexpr const char* kTensOrd[] = {
        "",           "décimo",       "vigésimo",   "trigésimo", "quadragésimo", "quinquagésimo",
        "sexagésimo", "septuagésimo", "octogésimo", "nonagésimo"};
    static constexpr const char* kHundredsOrd[] = {"",
                                                   "centésimo",
                                                   "ducentésimo",
                                                   "trecentésimo",
                                                   "quadringentésimo",
                                                   "quingentésimo",
                                                   "sexcentésimo",
                                                   "septingentésimo",
                                                   "octingentésimo",
                                                   "noningentésimo"};
    std::vector<std::string> words;
    if (n >= 1000) {
        words.push_back(n / 1000 == 1 ? "milésimo" : cardinal(n / 1000) + " milésimo");
    }
    if (n / 100 % 10) {
        words.push_back(kHundredsOrd[n / 100 % 10]);
    }
    if (n / 10 % 10) {
        words.push_back(kTensOrd[n / 10 % 10]);
    }
    if (n % 10) {
        words.push_back(kUnitsOrd[n % 10]);
    }
    std::string s;
    for (auto w : words) {
        if (gender == Gender::Feminine && !w.empty() && w.back() == 'o') {
            w.back() = 'a';
        }
        s += (s.empty() ? "" : " ") + w;
    }
    return s;
}

std::pair<size_t, size_t> NormalizedText::originalSpan(size_t offset, size_t length) const {
    size_t begin = std::string::npos;
    size_t end = 0;
    for (const auto& p : pieces) {
        const bool overlaps = p.textOffset < offset + std::max<size_t>(length, 1) &&
                              offset < p.textOffset + p.textLength;
        if (!overlaps) {
            continue;
        }
        if (p.textLength == p.originalLength) {  // copied verbatim: map byte for byte
            const size_t from = std::max(offset, p.textOffset) - p.textOffset + p.originalOffset;
            const size_t to = std::min(offset + length, p.textOffset + p.textLength) -
                              p.textOffset + p.originalOffset;
            begin = std::min(begin, from);
            end = std::max(end, to);
        } else {  // expanded: the whole original token
            begin = std::min(begin, p.originalOffset);
            end = std::max(end, p.originalOffset + p.originalLength);
        }
    }
    if (begin == std::string::npos) {
        return {offset, length};
    }
    return {begin, end - begin};
}

NormalizedText normalize(std::string_view text) {
    NormalizedText out;
    const std::string input(text);
    size_t verbatimStart = 0;
    const auto flushVerbatim = [&](size_t upTo) {
        if (upTo > verbatimStart) {
            out.pieces.push_back(
                {out.text.size(), upTo - verbatimStart, verbatimStart, upTo - verbatimStart});
            out.text.append(input, verbatimStart, upTo - verbatimStart);
        }
    };
    size_t i = 0;
    while (i < input.size()) {
        const bool boundary = i == 0 || !isWordByte(input[i - 1]);
        bool matched = false;
        if (boundary) {
            for (const auto& rule : rules()) {
                std::smatch m;
                if (!std::regex_search(input.cbegin() + static_cast<long>(i), input.cend(), m,
                                       rule.pattern, std::regex_constants::match_continuous)) {
                    continue;
                }
                const size_t length = static_cast<size_t>(m.length(0));
                const size_t after = i + length;
                // The token must end at a word boundary ("14h30" but not "14horas").
                if (after < input.size() && isWordByte(input[after]) &&
                    isWordByte(input[after - 1])) {
                    continue;
                }
                const auto replacement = rule.expand(m, std::string_view(input).substr(after));
                if (!replacement) {
                    continue;
                }
                flushVerbatim(i);
                out.pieces.push_back({out.text.size(), replacement->size(), i, length});
                out.text += *replacement;
                i = after;
                verbatimStart = i;
                matched = true;
                break;
            }
        }
        if (!matched) {
            ++i;
        }
    }
    flushVerbatim(input.size());
    return out;
}

}  // namespace rosto::tts
