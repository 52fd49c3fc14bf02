#include "track_format.hpp"

#include <sstream>

#include "rosto/core/text.hpp"

namespace rosto::cli {

namespace {

std::string neighbourGroup(const synth::VisemeTrack& track, const synth::PhoneticTables& tables,
                           long index) {
    if (index < 0 || index >= static_cast<long>(track.phones.size())) {
        return "#";
    }
    return tables.groupOf(track.phones[static_cast<size_t>(index)].phone).representative;
}

}  // namespace

std::string formatTrack(const synth::VisemeTrack& track, const synth::PhoneticTables& tables,
                        bool explain) {
    std::ostringstream text;
    text << "start_ms\tduration_ms\tphone\tviseme\timage";
    if (explain) {
        text << "\tleft\tright\trule";
    }
    text << '\n';
    for (size_t i = 0; i < track.phones.size(); ++i) {
        const auto& pv = track.phones[i];
        const auto& viseme = tables.visemes()[pv.viseme];
        text << core::text::formatMs(pv.timed.startMs) << '\t'
             << core::text::formatMs(pv.timed.durationMs) << '\t'
             << tables.phones()[pv.phone].symbol << '\t' << viseme.name << '\t' << viseme.index;
        if (explain) {
            const auto kind = tables.groupOf(pv.phone).kind;
            std::string left = "-";
            std::string right = "-";
            if (kind == synth::SegmentKind::Consonant) {
                left = synth::contextClassLetter(pv.context.left);
                right = synth::contextClassLetter(pv.context.right);
            } else if (kind == synth::SegmentKind::Vowel) {
                left = neighbourGroup(track, tables, static_cast<long>(i) - 1);
                right = neighbourGroup(track, tables, static_cast<long>(i) + 1);
            }
            text << '\t' << left << '\t' << right << '\t'
                 << synth::contextRuleName(pv.context.rule);
        }
        text << '\n';
    }
    return text.str();
}

std::string formatPlainPhones(const synth::Transcription& t) {
    std::ostringstream text;
    for (const auto& p : t.phones) {
        text << p.symbol << '\t' << core::text::formatMs(p.durationMs) << '\n';
    }
    return text.str();
}

}  // namespace rosto::cli
