#include "rosto/espeak/espeak_phonemes.hpp"

#include <map>
#include <optional>

#include "rosto/core/text.hpp"
#include "rosto/synth/phone_symbol.hpp"

namespace rosto::espeak {

namespace {

enum class Kind { Phones, Pause, GiveAway, NasalCoda };

struct Entry {
    Kind kind;
    std::vector<std::string> phones;
};

const std::map<std::string, Entry>& table() {
    static const std::map<std::string, Entry> t = {
        // oral vowels
        {"a", {Kind::Phones, {"a"}}},
        {"e", {Kind::Phones, {"e"}}},
        {"E", {Kind::Phones, {"ɛ"}}},
        {"i", {Kind::Phones, {"i"}}},
        {"o", {Kind::Phones, {"o"}}},
        {"O", {Kind::Phones, {"ɔ"}}},
        {"u", {Kind::Phones, {"u"}}},
        {"U", {Kind::Phones, {"ʊ"}}},
        {"y", {Kind::Phones, {"ɪ"}}},
        {"&", {Kind::Phones, {"ɐ"}}},
        {"@", {Kind::Phones, {"ɐ"}}},
        // nasal vowels (e~ and i~ were not seen, mapped in case a later eSpeak emits them)
        {"&~", {Kind::Phones, {"ɐ̃"}}},
        {"a~", {Kind::Phones, {"ɐ̃"}}},
        {"u~", {Kind::Phones, {"ũ"}}},
        {"o~", {Kind::Phones, {"õ"}}},
        {"e~", {Kind::Phones, {"ẽ"}}},
        {"i~", {Kind::Phones, {"ĩ"}}},
        // diphthongs: one event, two key poses
        {"&U~", {Kind::Phones, {"ɐ̃", "ʊ"}}},
        {"&I~", {Kind::Phones, {"ɐ̃", "ɪ"}}},
        {"o~I~", {Kind::Phones, {"õ", "ɪ"}}},
        {"u~I~", {Kind::Phones, {"ũ", "ɪ"}}},
        {"e~I~", {Kind::Phones, {"ẽ", "ɪ"}}},
        {"aI", {Kind::Phones, {"a", "ɪ"}}},
        {"aU", {Kind::Phones, {"a", "ʊ"}}},
        {"eI", {Kind::Phones, {"e", "ɪ"}}},
        {"eU", {Kind::Phones, {"e", "ʊ"}}},
        {"EI", {Kind::Phones, {"ɛ", "ɪ"}}},
        {"EU", {Kind::Phones, {"ɛ", "ʊ"}}},
        {"iU", {Kind::Phones, {"i", "ʊ"}}},
        {"oI", {Kind::Phones, {"o", "ɪ"}}},
        {"OI", {Kind::Phones, {"ɔ", "ɪ"}}},
        {"uI", {Kind::Phones, {"u", "ɪ"}}},
        // glides
        {"j", {Kind::Phones, {"j"}}},
        {"w", {Kind::Phones, {"w"}}},
        // consonants
        {"p", {Kind::Phones, {"p"}}},
        {"b", {Kind::Phones, {"b"}}},
        {"t", {Kind::Phones, {"t"}}},
        {"d", {Kind::Phones, {"d"}}},
        {"k", {Kind::Phones, {"k"}}},
        {"g", {Kind::Phones, {"g"}}},
        {"tS", {Kind::Phones, {"tʃ"}}},
        {"dZ", {Kind::Phones, {"dʒ"}}},
        {"f", {Kind::Phones, {"f"}}},
        {"v", {Kind::Phones, {"v"}}},
        {"s", {Kind::Phones, {"s"}}},
        {"z", {Kind::Phones, {"z"}}},
        {"s#", {Kind::Phones, {"s"}}},
        {"z#", {Kind::Phones, {"z"}}},
        {"S", {Kind::Phones, {"ʃ"}}},
        {"Z", {Kind::Phones, {"ʒ"}}},
        {"x", {Kind::Phones, {"x"}}},
        {"m", {Kind::Phones, {"m"}}},
        {"n", {Kind::Phones, {"n"}}},
        {"n^", {Kind::Phones, {"ɲ"}}},
        {"l", {Kind::Phones, {"l"}}},
        {"l^", {Kind::Phones, {"ʎ"}}},
        {"*", {Kind::Phones, {"ɾ"}}},
        {"R", {Kind::Phones, {"r"}}},
        {"r", {Kind::Phones, {"r"}}},
        // no articulation of their own
        {"N", {Kind::NasalCoda, {}}},
        {"@-", {Kind::GiveAway, {}}},
        {";", {Kind::GiveAway, {}}},
        {"_", {Kind::Pause, {}}},
        {"_:", {Kind::Pause, {}}},
        {"_!", {Kind::Pause, {}}},
        {"_|", {Kind::Pause, {}}},
    };
    return t;
}

struct Segment {
    std::string phone;  // "" for GiveAway, "#" for pauses
    double durationMs;
    Kind kind;
};

bool isVowel(const std::string& p) {
    static const std::vector<std::string> kVowels = {"a", "e", "ɛ", "i", "o", "ɔ", "u", "ʊ", "ɪ",
                                                     "ɐ", "ɐ̃", "ũ", "õ", "ẽ", "ĩ", "j", "w"};
    for (const auto& v : kVowels) {
        if (p == v) {
            return true;
        }
    }
    return false;
}

std::string nasalised(const std::string& vowel) {
    static const std::map<std::string, std::string> kNasal = {{"a", "ɐ̃"}, {"ɐ", "ɐ̃"}, {"e", "ẽ"},
                                                              {"i", "ĩ"}, {"o", "õ"}, {"u", "ũ"}};
    const auto it = kNasal.find(vowel);
    return it == kNasal.end() ? vowel : it->second;
}

const Entry* lookup(const std::string& mnemonic, const core::WarningSink& warn) {
    const auto& t = table();
    if (const auto it = t.find(mnemonic); it != t.end()) {
        return &it->second;
    }
    for (size_t n = mnemonic.size(); n-- > 1;) {
        if (const auto it = t.find(mnemonic.substr(0, n)); it != t.end()) {
            if (warn) {
                warn("eSpeak phoneme '" + mnemonic + "' is not in the table; using '" +
                     mnemonic.substr(0, n) + "'");
            }
            return &it->second;
        }
    }
    if (warn) {
        warn("eSpeak phoneme '" + mnemonic + "' is not in the table; treated as a pause");
    }
    return &t.at("_");
}

// Gives segment i's time to its neighbours (half each, all to the one that exists) and removes it.
void giveAway(std::vector<Segment>& s, size_t i) {
    const bool hasPrevious = i > 0;
    const bool hasNext = i + 1 < s.size();
    if (hasPrevious && hasNext) {
        s[i - 1].durationMs += s[i].durationMs / 2;
        s[i + 1].durationMs += s[i].durationMs / 2;
    } else if (hasPrevious) {
        s[i - 1].durationMs += s[i].durationMs;
    } else if (hasNext) {
        s[i + 1].durationMs += s[i].durationMs;
    } else {
        s[i] = {"#", s[i].durationMs, Kind::Pause};
        return;
    }
    s.erase(s.begin() + static_cast<long>(i));
}

// Runs of pauses merged, then short inner pauses passed to their neighbours.
void tidyPauses(std::vector<Segment>& s, double minRestPauseMs) {
    for (size_t i = 1; i < s.size();) {
        if (s[i].kind == Kind::Pause && s[i - 1].kind == Kind::Pause) {
            s[i - 1].durationMs += s[i].durationMs;
            s.erase(s.begin() + static_cast<long>(i));
        } else {
            ++i;
        }
    }
    for (size_t i = 0; i < s.size();) {
        const bool inner = i > 0 && i + 1 < s.size();
        if (s[i].kind == Kind::Pause && inner && s[i].durationMs < minRestPauseMs) {
            giveAway(s, i);
        } else if (s[i].kind == Kind::Pause && s[i].durationMs <= 0 && s.size() > 1) {
            s.erase(s.begin() + static_cast<long>(i));
        } else {
            ++i;
        }
    }
}

}  // namespace

synth::Transcription mapEspeakPhonemes(const std::vector<RawPhoneme>& events, double endMs,
                                       const core::WarningSink& warn,
                                       const PhonemeMapOptions& options) {
    std::vector<Segment> s;
    if (!events.empty() && events.front().startMs > 0) {
        s.push_back({"#", events.front().startMs, Kind::Pause});
    }
    for (size_t i = 0; i < events.size(); ++i) {
        const double end = i + 1 < events.size() ? events[i + 1].startMs : endMs;
        const double duration = std::max(0.0, end - events[i].startMs);
        const Entry* e = lookup(events[i].mnemonic, warn);
        if (e->kind == Kind::Phones) {
            for (const auto& p : e->phones) {
                s.push_back({p, duration / static_cast<double>(e->phones.size()), Kind::Phones});
            }
        } else {
            s.push_back({e->kind == Kind::Pause ? "#" : "", duration, e->kind});
        }
    }
    // "l j" before a vowel is how eSpeak writes ʎ ("filho" f i l j U).
    for (size_t i = 0; i + 2 < s.size(); ++i) {
        if (s[i].phone == "l" && s[i + 1].phone == "j" && isVowel(s[i + 2].phone)) {
            s[i] = {"ʎ", s[i].durationMs + s[i + 1].durationMs, Kind::Phones};
            s.erase(s.begin() + static_cast<long>(i) + 1);
        }
    }
    // N nasalises the vowel before it and lends it its time; with no vowel before, it is [ŋ].
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i].kind != Kind::NasalCoda) {
            continue;
        }
        if (i > 0 && s[i - 1].kind == Kind::Phones && isVowel(s[i - 1].phone)) {
            s[i - 1].phone = nasalised(s[i - 1].phone);
            s[i - 1].durationMs += s[i].durationMs;
            s.erase(s.begin() + static_cast<long>(i));
            --i;
        } else {
            s[i] = {"ŋ", s[i].durationMs, Kind::Phones};
        }
    }
    for (size_t i = 0; i < s.size();) {
        if (s[i].kind == Kind::GiveAway) {
            giveAway(s, i);
        } else {
            ++i;
        }
    }
    tidyPauses(s, options.minRestPauseMs);

    synth::Transcription t;
    t.source = "eSpeak NG";
    double clock = 0;
    for (const auto& seg : s) {
        // The same spelling the phonetic tables print (nasal vowels as base + combining tilde).
        t.phones.push_back({synth::normalizePhoneSymbol(seg.phone), clock, seg.durationMs, 0});
        clock += seg.durationMs;
    }
    // Rounding in the sums above must not leave the total short of the audio.
    if (!t.phones.empty()) {
        t.phones.back().durationMs = endMs - t.phones.back().startMs;
    } else if (endMs > 0) {
        t.phones.push_back({"#", 0, endMs, 0});
    }
    return t;
}

}  // namespace rosto::espeak
