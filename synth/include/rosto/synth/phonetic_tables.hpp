#pragma once

// The phonetic tables of docs/visemes.md, loaded from a data file (config/phonetics/pt-br.visemes)
// so that a phonetician can change a cell without a rebuild.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rosto::synth {

enum class VisemeClass { Rest, Consonant, Vowel };
enum class SegmentKind { Silence, Consonant, Vowel };

// Context classes of the consonant grids: '#' (pause, left only), and the extreme vowels
// reduced to I, A, U.
enum class ContextClass { Pause, I, A, U };
char contextClassLetter(ContextClass c);

using VisemeId = int;  // position in PhoneticTables::visemes()
using GroupId = int;   // position in PhoneticTables::groups()
using PhoneId = int;   // position in PhoneticTables::phones()

struct Viseme {
    int index = 0;  // canonical image index (1..34)
    std::string name;
    VisemeClass visemeClass = VisemeClass::Rest;
};

struct Phone {
    std::string symbol;  // normalised IPA
    GroupId group = 0;
};

struct HomophemeGroup {
    std::string representative;
    SegmentKind kind = SegmentKind::Silence;
    std::vector<PhoneId> members;
    // Vowel groups only.
    VisemeId defaultViseme = -1;
    ContextClass contextClass = ContextClass::A;
    // Consonant groups only: grid[left][right], left in {#, I, A, U}, right in {I, A, U}.
    std::array<std::array<VisemeId, 3>, 4> grid{};
};

struct VowelContextRule {
    GroupId vowel;
    VisemeId viseme;
    GroupId left;
    GroupId right;
};

class PhoneticTables {
  public:
    // Reads and validates a tables file; throws InputError naming the file and line.
    static PhoneticTables load(const std::filesystem::path& path);
    static PhoneticTables parse(std::string_view content, const std::string& sourceName);

    const std::vector<Viseme>& visemes() const { return visemes_; }
    const std::vector<HomophemeGroup>& groups() const { return groups_; }
    const std::vector<Phone>& phones() const { return phones_; }
    const std::vector<VowelContextRule>& vowelContextRules() const { return vowelRules_; }

    VisemeId restViseme() const { return restViseme_; }
    GroupId silenceGroup() const { return silenceGroup_; }
    std::optional<VisemeId> findViseme(std::string_view name) const;
    std::optional<GroupId> findGroup(std::string_view representative) const;

    // Looks a written symbol up (after normalisation and aliases).
    std::optional<PhoneId> findPhone(std::string_view symbol) const;
    // Every symbol findPhone accepts, for error messages.
    std::vector<std::string> acceptedSymbols() const;

    const HomophemeGroup& groupOf(PhoneId phone) const { return groups_[phones_[phone].group]; }
    bool isCodaPhone(PhoneId phone) const { return codaPhone_[phone]; }
    bool isOnsetObstruent(PhoneId phone) const { return onsetObstruent_[phone]; }
    bool isOnsetLiquid(PhoneId phone) const { return onsetLiquid_[phone]; }
    ContextClass epentheticContext() const { return epentheticContext_; }
    std::pair<ContextClass, ContextClass> loneConsonantContext() const { return loneContext_; }

    VisemeId consonantViseme(GroupId group, ContextClass left, ContextClass right) const;

    // [lip-reading]: a viseme a lip reader must see whole (a bilabial closure, a labiodental, a
    // rounding): no blink is started over it. False for every viseme of tables without one.
    bool isLipReadingKey(VisemeId viseme) const {
        return viseme >= 0 && static_cast<size_t>(viseme) < lipReadingKey_.size() &&
               lipReadingKey_[static_cast<size_t>(viseme)];
    }

  private:
    friend class TablesParser;
    std::vector<Viseme> visemes_;
    std::vector<HomophemeGroup> groups_;
    std::vector<Phone> phones_;
    std::vector<std::pair<std::string, PhoneId>> aliases_;
    std::vector<VowelContextRule> vowelRules_;
    std::vector<bool> codaPhone_;
    std::vector<bool> onsetObstruent_;
    std::vector<bool> onsetLiquid_;
    std::vector<bool> lipReadingKey_;
    VisemeId restViseme_ = -1;
    GroupId silenceGroup_ = -1;
    ContextClass epentheticContext_ = ContextClass::I;
    std::pair<ContextClass, ContextClass> loneContext_{ContextClass::Pause, ContextClass::A};
};

}  // namespace rosto::synth
