#include "rosto/synth/phone_symbol.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "rosto/core/utf8.hpp"

namespace rosto::synth {

namespace {

constexpr int32_t kCombiningTilde = 0x0303;

bool isCombining(int32_t cp) {
    return cp >= 0x0300 && cp <= 0x036F;
}

// Canonical combining class for the combining diacritics block, enough to order marks the way
// NFD does (below-marks, 220, before above-marks, 230).
int combiningClass(int32_t cp) {
    static constexpr std::pair<int32_t, int32_t> kBelow[] = {
        {0x0316, 0x0319}, {0x031C, 0x0320}, {0x0323, 0x0326}, {0x0329, 0x0333}, {0x0339, 0x033C},
        {0x0347, 0x0349}, {0x034D, 0x034E}, {0x0353, 0x0356}, {0x0359, 0x035A}};
    for (const auto& [lo, hi] : kBelow) {
        if (cp >= lo && cp <= hi) {
            return 220;
        }
    }
    if (cp == 0x0334 || cp == 0x0335 || cp == 0x0336 || cp == 0x0337 || cp == 0x0338) {
        return 1;  // overlays
    }
    return 230;
}

// Precomposed letters a Portuguese keyboard produces for nasal vowels.
int32_t baseOfTildeLetter(int32_t cp) {
    switch (cp) {
        case 0x00E3:
            return 'a';  // ã
        case 0x1EBD:
            return 'e';  // ẽ
        case 0x0129:
            return 'i';  // ĩ
        case 0x00F5:
            return 'o';  // õ
        case 0x0169:
            return 'u';  // ũ
        case 0x1EF9:
            return 'y';  // ỹ
        default:
            return 0;
    }
}

bool isDroppedMark(int32_t cp) {
    return cp == 0x0361 || cp == 0x035C ||  // tie bars
           cp == 0x02C8 || cp == 0x02CC ||  // primary, secondary stress
           cp == 0x02D0 || cp == 0x02D1;    // long, half-long
}

}  // namespace

std::string normalizePhoneSymbol(std::string_view symbol) {
    std::vector<int32_t> cps;
    for (const int32_t cp : core::utf8::decodeAll(symbol)) {
        if (isDroppedMark(cp)) {
            continue;
        }
        if (const int32_t base = baseOfTildeLetter(cp)) {
            cps.push_back(base);
            cps.push_back(kCombiningTilde);
        } else {
            cps.push_back(cp);
        }
    }
    // Order each run of combining marks by combining class (stable, as NFD does).
    for (size_t i = 0; i < cps.size();) {
        if (!isCombining(cps[i])) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < cps.size() && isCombining(cps[j])) {
            ++j;
        }
        std::stable_sort(
            cps.begin() + static_cast<long>(i), cps.begin() + static_cast<long>(j),
            [](int32_t a, int32_t b) { return combiningClass(a) < combiningClass(b); });
        i = j;
    }
    std::string out;
    for (const int32_t cp : cps) {
        core::utf8::append(out, static_cast<uint32_t>(cp));
    }
    return out;
}

}  // namespace rosto::synth
