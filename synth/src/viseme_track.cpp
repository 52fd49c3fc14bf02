#include "rosto/synth/viseme_track.hpp"

#include <algorithm>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::synth {

const char* contextRuleName(ContextRule rule) {
    switch (rule) {
        case ContextRule::Pause:
            return "pause";
        case ContextRule::Vowel:
            return "vowel";
        case ContextRule::VowelContext:
            return "vowel-context";
        case ContextRule::Onset:
            return "onset";
        case ContextRule::OnsetObstruent:
            return "onset-obstruent";
        case ContextRule::OnsetLiquid:
            return "onset-liquid";
        case ContextRule::Coda:
            return "coda";
        case ContextRule::Epenthesis:
            return "epenthesis";
        case ContextRule::Lone:
            return "lone";
    }
    return "?";
}

std::vector<PhoneId> resolvePhones(const Transcription& t, const PhoneticTables& tables) {
    std::vector<PhoneId> ids;
    ids.reserve(t.phones.size());
    for (const auto& p : t.phones) {
        const auto id = tables.findPhone(p.symbol);
        if (!id) {
            std::string accepted;
            for (const auto& s : tables.acceptedSymbols()) {
                accepted += (accepted.empty() ? "" : " ") + s;
            }
            throw core::InputError(t.source, p.line,
                                   "unknown phone symbol " + core::text::echoed(p.symbol) +
                                       "; accepted (IPA): " + accepted);
        }
        ids.push_back(*id);
    }
    return ids;
}

namespace {

SegmentKind kindOf(PhoneId p, const PhoneticTables& tables) {
    return tables.groupOf(p).kind;
}

// Context class a segment gives its neighbouring consonants: a vowel's extreme, or '#'.
ContextClass boundaryClass(const std::vector<PhoneId>& phones, long index,
                           const PhoneticTables& tables) {
    if (index < 0 || index >= static_cast<long>(phones.size())) {
        return ContextClass::Pause;
    }
    const auto& g = tables.groupOf(phones[static_cast<size_t>(index)]);
    return g.kind == SegmentKind::Vowel ? g.contextClass : ContextClass::Pause;
}

// Assigns contexts to the consonants of the run [begin, end), between boundaries L and R.
void contextsOfRun(const std::vector<PhoneId>& phones, size_t begin, size_t end, ContextClass L,
                   ContextClass R, const PhoneticTables& tables, std::vector<Context>& out) {
    const ContextClass virtualI = tables.epentheticContext();
    if (end - begin == 1 && L == ContextClass::Pause && R == ContextClass::Pause) {
        const auto [left, right] = tables.loneConsonantContext();
        out[begin] = {left, right, ContextRule::Lone};
        return;
    }
    ContextClass left = L;  // nearest vowel (real or virtual) or '#' before the current onset
    size_t i = begin;
    while (i < end) {
        const bool hasNext = i + 1 < end;
        if (hasNext && tables.isOnsetObstruent(phones[i]) && tables.isOnsetLiquid(phones[i + 1])) {
            const bool needsVirtual = i + 2 < end || R == ContextClass::Pause;
            const ContextClass right = needsVirtual ? virtualI : R;
            out[i] = {left, right, ContextRule::OnsetObstruent};
            out[i + 1] = {right, right, ContextRule::OnsetLiquid};
            if (needsVirtual) {
                left = virtualI;
            }
            i += 2;
            continue;
        }
        const bool closesSyllable = hasNext || R == ContextClass::Pause;
        if (tables.isCodaPhone(phones[i]) && closesSyllable && left != ContextClass::Pause) {
            out[i] = {left, left, ContextRule::Coda};
        } else if (!hasNext && R != ContextClass::Pause) {
            out[i] = {left, R, ContextRule::Onset};
        } else {
            // Neither an onset before a vowel nor a coda: Brazilians insert [i] after it.
            out[i] = {left, virtualI, ContextRule::Epenthesis};
            left = virtualI;
        }
        ++i;
    }
}

}  // namespace

std::vector<Context> findContexts(const std::vector<PhoneId>& phones,
                                  const PhoneticTables& tables) {
    std::vector<Context> out(phones.size());
    size_t i = 0;
    while (i < phones.size()) {
        const SegmentKind kind = kindOf(phones[i], tables);
        if (kind == SegmentKind::Silence) {
            out[i] = {ContextClass::Pause, ContextClass::Pause, ContextRule::Pause};
            ++i;
        } else if (kind == SegmentKind::Vowel) {
            out[i] = {boundaryClass(phones, static_cast<long>(i) - 1, tables),
                      boundaryClass(phones, static_cast<long>(i) + 1, tables), ContextRule::Vowel};
            ++i;
        } else {
            size_t end = i;
            while (end < phones.size() && kindOf(phones[end], tables) == SegmentKind::Consonant) {
                ++end;
            }
            contextsOfRun(phones, i, end, boundaryClass(phones, static_cast<long>(i) - 1, tables),
                          boundaryClass(phones, static_cast<long>(end), tables), tables, out);
            i = end;
        }
    }
    return out;
}

namespace {

VisemeId vowelViseme(const std::vector<PhoneId>& phones, size_t i, const PhoneticTables& tables,
                     Context& context) {
    const GroupId group = tables.phones()[phones[i]].group;
    for (const auto& rule : tables.vowelContextRules()) {
        if (rule.vowel == group && i > 0 && i + 1 < phones.size() &&
            tables.phones()[phones[i - 1]].group == rule.left &&
            tables.phones()[phones[i + 1]].group == rule.right) {
            context.rule = ContextRule::VowelContext;
            return rule.viseme;
        }
    }
    return tables.groups()[group].defaultViseme;
}

}  // namespace

VisemeTrack buildVisemeTrack(const Transcription& t, const PhoneticTables& tables,
                             const TrackOptions& options) {
    const std::vector<PhoneId> phones = resolvePhones(t, tables);
    std::vector<Context> contexts = findContexts(phones, tables);

    VisemeTrack track;
    track.startMs = t.phones.empty() ? 0 : t.phones.front().startMs;
    track.endMs = t.endMs();
    track.keys.push_back({track.startMs, tables.restViseme()});
    for (size_t i = 0; i < phones.size(); ++i) {
        const auto& group = tables.groupOf(phones[i]);
        PhoneViseme pv{t.phones[i], phones[i], tables.restViseme(), contexts[i]};
        switch (group.kind) {
            case SegmentKind::Silence:
                break;
            case SegmentKind::Vowel:
                pv.viseme = vowelViseme(phones, i, tables, pv.context);
                break;
            case SegmentKind::Consonant:
                pv.viseme = tables.consonantViseme(tables.phones()[phones[i]].group,
                                                   pv.context.left, pv.context.right);
                break;
        }
        const double start = pv.timed.startMs;
        const double duration = pv.timed.durationMs;
        if (group.kind == SegmentKind::Silence && duration > 2 * options.pauseRampMs) {
            track.keys.push_back({start + options.pauseRampMs, pv.viseme});
            track.keys.push_back({start + duration - options.pauseRampMs, pv.viseme});
        } else {
            track.keys.push_back({start + duration / 2, pv.viseme});
        }
        track.phones.push_back(std::move(pv));
    }
    track.keys.push_back({track.endMs, tables.restViseme()});
    return track;
}

VisemeTrack interruptedAt(const VisemeTrack& track, double atMs, VisemeId rest, double rampMs) {
    if (atMs >= track.endMs || track.keys.empty()) {
        return track;  // it had already finished
    }
    VisemeTrack out;
    out.startMs = track.startMs;
    for (const auto& p : track.phones) {
        if (p.timed.startMs < atMs) {
            out.phones.push_back(p);
        }
    }
    const auto next = std::upper_bound(track.keys.begin(), track.keys.end(), atMs,
                                       [](double t, const KeyPose& k) { return t < k.timeMs; });
    if (next == track.keys.begin()) {
        out.keys = {{atMs, rest}};
        out.endMs = atMs;
        return out;
    }
    KeyPose k0 = *(next - 1);
    KeyPose k1 = *next;  // atMs lies in [k0, k1)
    // Finish the movement under way within half the ramp, without a jump: both keys are moved in
    // time so that the pose at atMs (its fraction s of the segment) is unchanged.
    const double finish = rampMs / 2;
    if (k1.timeMs - atMs > finish) {
        const double s = (atMs - k0.timeMs) / (k1.timeMs - k0.timeMs);
        k1.timeMs = atMs + finish;
        k0.timeMs = atMs - s * finish / (1 - s);
    }
    out.keys = {k0, k1};
    if (k1.viseme != rest) {
        out.keys.push_back({k1.timeMs + rampMs, rest});
    }
    out.endMs = out.keys.back().timeMs;
    return out;
}

}  // namespace rosto::synth
