// What a reply means on the screen, beside the engine: where its caption differs from its
// speech, how many places an entry has and what it expects, which questions are buttons.

#include "rosto/dialogue/reply.hpp"

#include "rosto/dialogue/format.hpp"

#include <algorithm>

#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/wording.hpp"

namespace rosto::dialogue {

std::pair<size_t, size_t> captionSpanOf(const Reply& reply, size_t offset, size_t length) {
    long long shift = 0;  // caption offset - say offset, past the pieces before `offset`
    for (const TextPiece& p : reply.pieces) {
        if (offset >= p.sayOffset + p.sayLength) {
            shift = static_cast<long long>(p.captionOffset + p.captionLength) -
                    static_cast<long long>(p.sayOffset + p.sayLength);
        } else if (offset + length > p.sayOffset) {
            return {p.captionOffset, p.captionLength};  // a word of the piece: all of it is lit
        } else {
            break;
        }
    }
    const long long start = static_cast<long long>(offset) + shift;
    if (start < 0 || static_cast<size_t>(start) >= reply.caption.size()) {
        return {reply.caption.size(), 0};
    }
    return {static_cast<size_t>(start),
            std::min(length, reply.caption.size() - static_cast<size_t>(start))};
}

std::string expectationOf(const InputRequest& input, const Wording& wording) {
    const auto n = std::to_string(placesOf(input));
    if (const auto line = rowOf(input.kind).expectation) {
        return Wording::filledIn(wording.*line, {{"n", n}});
    }
    if (input.kind == InputKind::Money) {  // "Um valor de R$ 4,40 a R$ 200,00"
        const auto reais = [](long long c) {
            return formatValue(Format::Money, decimalOf(c)).value_or("");
        };
        return input.min && input.max
                   ? Wording::filledIn(wording.expectMoney,
                                       {{"min", reais(*input.min)}, {"max", reais(*input.max)}})
                   : wording.expectMoneyAny;
    }
    if (input.kind != InputKind::Digits) {
        return {};  // a yes or no is answered by its buttons
    }
    if (input.length > 0) {
        return Wording::filledIn(wording.expectDigits, {{"n", n}});
    }
    if (input.min && input.max) {
        return Wording::filledIn(wording.expectRange, {{"min", std::to_string(*input.min)},
                                                       {"max", std::to_string(*input.max)}});
    }
    return wording.expectNumber;
}

bool answeredByButtons(const Ask& ask) {
    return ask.kind == InputKind::Digits && ask.length == 0 && ask.min && ask.max &&
           *ask.min >= 0 && *ask.max <= 9 && *ask.max >= *ask.min &&
           *ask.max - *ask.min + 1 <= static_cast<long long>(kMaxOptions);
}

}  // namespace rosto::dialogue
