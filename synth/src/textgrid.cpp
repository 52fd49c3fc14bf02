// Praat TextGrid reader. The long and the short text formats carry the same sequence of
// numbers, strings and <flags>; the long one adds labels ("xmin =", "item [1]:"), which the
// tokenizer skips, so one grammar reads both.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/transcription.hpp"

namespace rosto::synth {

namespace {

struct Token {
    enum class Kind { Number, String, Flag, End } kind = Kind::End;
    std::string text;
    double number = 0;
    int line = 0;
};

class Tokenizer {
  public:
    Tokenizer(std::string_view s, std::string source) : s_(s), source_(std::move(source)) {}

    Token next() {
        for (;;) {
            skipSpace();
            if (i_ >= s_.size()) {
                return {Token::Kind::End, "", 0, line_};
            }
            const char c = s_[i_];
            if (c == '!') {  // comment to end of line
                while (i_ < s_.size() && s_[i_] != '\n' && s_[i_] != '\r') {
                    ++i_;
                }
            } else if (c == '"') {
                return readString();
            } else if (c == '<') {
                return readFlag();
            } else if (c == '[') {  // item index "[1]" of the long format
                while (i_ < s_.size() && s_[i_] != ']') {
                    advance();
                }
                ++i_;
            } else if (startsNumber()) {
                return readNumber();
            } else {  // a label such as "xmin", "=", "intervals:", "tiers?"
                while (i_ < s_.size() && !isSpace(s_[i_]) && s_[i_] != '"' && s_[i_] != '[') {
                    ++i_;
                }
            }
        }
    }

  private:
    static bool isSpace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
    }

    void advance() {
        if (s_[i_] == '\n' || (s_[i_] == '\r' && (i_ + 1 >= s_.size() || s_[i_ + 1] != '\n'))) {
            ++line_;
        }
        ++i_;
    }

    void skipSpace() {
        while (i_ < s_.size() && isSpace(s_[i_])) {
            advance();
        }
    }

    bool startsNumber() const {
        const char c = s_[i_];
        if (c >= '0' && c <= '9') {
            return true;
        }
        if ((c == '-' || c == '+' || c == '.') && i_ + 1 < s_.size()) {
            const char d = s_[i_ + 1];
            return (d >= '0' && d <= '9') || (d == '.' && c != '.');
        }
        return false;
    }

    Token readString() {
        Token t{Token::Kind::String, "", 0, line_};
        ++i_;
        for (;;) {
            if (i_ >= s_.size()) {
                throw core::InputError(source_, t.line,
                                       "string starting here is never closed (missing \")");
            }
            if (s_[i_] == '"') {
                if (i_ + 1 < s_.size() && s_[i_ + 1] == '"') {  // "" is an escaped quote
                    t.text += '"';
                    i_ += 2;
                    continue;
                }
                ++i_;
                return t;
            }
            t.text += s_[i_];
            advance();
        }
    }

    Token readFlag() {
        Token t{Token::Kind::Flag, "", 0, line_};
        const size_t begin = i_;
        while (i_ < s_.size() && s_[i_] != '>' && !isSpace(s_[i_])) {
            ++i_;
        }
        if (i_ >= s_.size() || s_[i_] != '>') {
            throw core::InputError(source_, t.line,
                                   "flag starting with '<' is not closed with '>'");
        }
        ++i_;
        t.text = std::string(s_.substr(begin, i_ - begin));
        return t;
    }

    Token readNumber() {
        Token t{Token::Kind::Number, "", 0, line_};
        const size_t begin = i_;
        while (i_ < s_.size() && !isSpace(s_[i_])) {
            ++i_;
        }
        t.text = std::string(s_.substr(begin, i_ - begin));
        const char* first = t.text.data();
        if (*first == '+') {
            ++first;
        }
        const auto [ptr, ec] = std::from_chars(first, t.text.data() + t.text.size(), t.number);
        if (ec != std::errc() || ptr != t.text.data() + t.text.size() || !std::isfinite(t.number)) {
            throw core::InputError(source_, t.line, "malformed number '" + t.text + "'");
        }
        return t;
    }

    std::string_view s_;
    std::string source_;
    size_t i_ = 0;
    int line_ = 1;
};

struct Interval {
    double xmin, xmax;
    std::string label;
    int line;      // of the label
    int timeLine;  // of xmin, for timing errors
};

struct Tier {
    std::string className;
    std::string name;
    int line;
    std::vector<Interval> intervals;  // IntervalTier only
};

class TextGridReader {
  public:
    TextGridReader(std::string_view s, const std::string& source)
        : tok_(s, source), source_(source) {}

    std::vector<Tier> read() {
        const Token fileType = expect(Token::Kind::String, "the file type \"ooTextFile\"");
        if (fileType.text != "ooTextFile" && fileType.text != "ooTextFile short") {
            fail(fileType, "not a Praat text file: file type is \"" + fileType.text +
                               "\", expected \"ooTextFile\" (binary TextGrids are not supported)");
        }
        const Token objectClass = expect(Token::Kind::String, "the object class \"TextGrid\"");
        if (objectClass.text != "TextGrid") {
            fail(objectClass,
                 "object class is \"" + objectClass.text + "\", expected \"TextGrid\"");
        }
        expectNumber("the TextGrid's xmin");
        expectNumber("the TextGrid's xmax");
        const Token tiers = expect(Token::Kind::Flag, "<exists> (whether the TextGrid has tiers)");
        std::vector<Tier> result;
        if (tiers.text == "<absent>") {
            return result;
        }
        if (tiers.text != "<exists>") {
            fail(tiers, "expected <exists> or <absent>, found " + tiers.text);
        }
        const int tierCount = expectCount("the number of tiers");
        for (int k = 0; k < tierCount; ++k) {
            result.push_back(readTier(k + 1));
        }
        return result;
    }

  private:
    [[noreturn]] void fail(const Token& at, const std::string& message) const {
        throw core::InputError(source_, at.line, message);
    }

    static std::string describe(const Token& t) {
        switch (t.kind) {
            case Token::Kind::Number:
                return "number " + t.text;
            case Token::Kind::String:
                return "string \"" + t.text + "\"";
            case Token::Kind::Flag:
                return "flag " + t.text;
            case Token::Kind::End:
                return "end of file";
        }
        return "?";
    }

    Token expect(Token::Kind kind, const std::string& what) {
        Token t = tok_.next();
        if (t.kind != kind) {
            fail(t, "expected " + what + ", found " + describe(t));
        }
        return t;
    }

    double expectNumber(const std::string& what) {
        return expect(Token::Kind::Number, what + " (a number)").number;
    }

    int expectCount(const std::string& what) {
        const Token t = expect(Token::Kind::Number, what + " (a whole number)");
        if (t.number < 0 || t.number != std::floor(t.number) || t.number > 1e8) {
            fail(t, "expected " + what + " as a whole number >= 0, found " + t.text);
        }
        return static_cast<int>(t.number);
    }

    Tier readTier(int number) {
        const Token cls =
            expect(Token::Kind::String, "the class of tier " + std::to_string(number));
        const Token name =
            expect(Token::Kind::String, "the name of tier " + std::to_string(number));
        Tier tier{cls.text, name.text, name.line, {}};
        expectNumber("tier xmin");
        expectNumber("tier xmax");
        const std::string itemName = cls.text == "IntervalTier" ? "intervals" : "points";
        if (cls.text != "IntervalTier" && cls.text != "TextTier") {
            fail(cls, "unknown tier class \"" + cls.text +
                          "\", expected \"IntervalTier\" or \"TextTier\"");
        }
        const int count =
            expectCount("the number of " + itemName + " of tier \"" + name.text + "\"");
        for (int k = 0; k < count; ++k) {
            const std::string where =
                " of interval " + std::to_string(k + 1) + " in tier \"" + name.text + "\"";
            if (cls.text == "IntervalTier") {
                const Token xmin =
                    expect(Token::Kind::Number, "the start time" + where + " (a number)");
                const double xmax = expectNumber("the end time" + where);
                const Token label = expect(Token::Kind::String, "the label" + where);
                tier.intervals.push_back({xmin.number, xmax, label.text, label.line, xmin.line});
            } else {
                expectNumber("the time of point " + std::to_string(k + 1));
                expect(Token::Kind::String, "the mark of point " + std::to_string(k + 1));
            }
        }
        return tier;
    }

    Tokenizer tok_;
    std::string source_;
};

}  // namespace

Transcription parseTextGrid(std::string_view content, const std::string& source) {
    const std::string decoded = core::text::decodeTextFile(content, source);
    const std::vector<Tier> tiers = TextGridReader(decoded, source).read();

    const Tier* chosen = nullptr;
    for (const auto& tier : tiers) {
        const std::string name = core::text::lowerAscii(tier.name);
        if (name == "phones" || name == "phone") {
            if (tier.className != "IntervalTier") {
                throw core::InputError(
                    source, tier.line,
                    "tier \"" + tier.name +
                        "\" is a point tier (TextTier); phones need an interval tier");
            }
            chosen = &tier;
            break;
        }
    }
    if (chosen == nullptr) {
        for (const auto& tier : tiers) {
            if (tier.className == "IntervalTier") {
                chosen = &tier;
                break;
            }
        }
    }
    if (chosen == nullptr) {
        throw core::InputError(
            source, 0,
            "missing tier: no interval tier in the TextGrid (expected one named \"phones\")");
    }
    if (chosen->intervals.empty()) {
        throw core::InputError(source, chosen->line,
                               "tier \"" + chosen->name + "\" has no intervals");
    }

    // Praat writes times with full precision; allow for rounding in hand-edited files.
    constexpr double kToleranceS = 1e-6;
    Transcription t;
    t.source = source;
    const Interval* previous = nullptr;
    for (const auto& iv : chosen->intervals) {
        if (iv.xmax < iv.xmin) {
            throw core::InputError(source, iv.timeLine,
                                   "interval ends (" + core::text::formatMs(iv.xmax * 1000) +
                                       " ms) before it starts (" +
                                       core::text::formatMs(iv.xmin * 1000) + " ms)");
        }
        if (previous != nullptr && std::abs(iv.xmin - previous->xmax) > kToleranceS) {
            throw core::InputError(source, iv.timeLine,
                                   "interval starts at " + core::text::formatMs(iv.xmin * 1000) +
                                       " ms but the previous one ends at " +
                                       core::text::formatMs(previous->xmax * 1000) +
                                       " ms; intervals of a tier must be contiguous");
        }
        const std::string label(core::text::trim(iv.label));
        const double startMs = previous != nullptr ? t.endMs() : iv.xmin * 1000;
        checkTranscriptionBounds(source, iv.timeLine, startMs, iv.xmax * 1000 - startMs,
                                 t.phones.size() + 1);
        t.phones.push_back(
            {label.empty() ? "#" : label, startMs, iv.xmax * 1000 - startMs, iv.line});
        previous = &iv;
    }
    return t;
}

}  // namespace rosto::synth
