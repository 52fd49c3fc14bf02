#pragma once

// The photo session's guide, for the photographer and the spokesperson: the 34 visemes in
// canonical order, each with a Portuguese word or logatome whose sound to hold and where in it.
// The consonants' examples come from the consonant grids of the phonetic tables (the context
// that selects each viseme, as a vowel–consonant–vowel logatome), so a phonetician who changes a
// grid changes the guide; rest and vowels come from a small word list (capture-words.tsv).

#include <filesystem>
#include <string>
#include <vector>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::photo_builder {

struct CaptureStep {
    int index = 0;       // 1-34: the photo's file name (01.jpg…)
    std::string viseme;  // its name (p1, ʃ2, a…)
    std::string word;    // what to say ("upu", "pá")
    std::string hold;    // the moment to hold, in Portuguese ("o p de 'upu'…")
};

// core::InputError naming the word list's file and line for a malformed line or a viseme the
// tables do not have; every rest and vowel viseme must have its word.
std::vector<CaptureStep> captureGuide(const synth::PhoneticTables& tables,
                                      const std::filesystem::path& words);

// One line per viseme, after the shooting instructions.
std::string captureGuideText(const std::vector<CaptureStep>& steps);

// A printable page: the instructions, and for each viseme its example as `example` shows it
// (the built-in presenter's crop of the same viseme), inline.
std::string captureGuideHtml(const std::vector<CaptureStep>& steps,
                             const synth::ImageBase& example);

}  // namespace rosto::photo_builder
