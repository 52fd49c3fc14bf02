#include "filled_slots.hpp"

#include <algorithm>
#include <deque>

namespace rosto::dialogue {

FilledSlots::FilledSlots(const std::vector<std::vector<Way>>& ways, size_t start,
                         const std::set<std::string>& asked) {
    for (const auto& slot : asked) {
        bitOf_.emplace(slot, bitOf_.size());
    }
    words_ = (bitOf_.size() + 63) / 64;
    const size_t nodes = ways.size();
    // every node starts at "all": a set only shrinks at a meeting of paths
    in_.assign(nodes * words_, ~std::uint64_t{0});
    if (start >= nodes || words_ == 0) {
        return;
    }
    // the bits each way sets, once
    std::vector<std::vector<std::vector<size_t>>> setBits(nodes);
    for (size_t n = 0; n < nodes; ++n) {
        for (const Way& way : ways[n]) {
            std::vector<size_t> bits;
            for (const auto& slot : way.fills) {
                if (const auto it = bitOf_.find(slot); it != bitOf_.end()) {
                    bits.push_back(it->second);
                }
            }
            setBits[n].push_back(std::move(bits));
        }
    }
    std::vector<bool> reached(nodes, false), queued(nodes, false);
    std::fill_n(in_.begin() + static_cast<long>(start * words_), words_, 0);
    reached[start] = queued[start] = true;
    std::deque<size_t> work{start};
    std::vector<std::uint64_t> arriving(words_);
    // A node is looked at again only when what arrives at it shrank: each bit is cleared at most
    // once per node, so the work is bounded by the bits, whatever the graph's shape.
    while (!work.empty()) {
        const size_t n = work.front();
        work.pop_front();
        queued[n] = false;
        for (size_t w = 0; w < ways[n].size(); ++w) {
            const size_t target = ways[n][w].target;
            if (target == start || target >= nodes) {
                continue;  // the start begins with nothing, whatever leads back to it
            }
            std::copy_n(in_.begin() + static_cast<long>(n * words_), words_, arriving.begin());
            for (const size_t bit : setBits[n][w]) {
                arriving[bit / 64] |= std::uint64_t{1} << (bit % 64);
            }
            std::uint64_t* acc = in_.data() + target * words_;
            bool shrank = !reached[target];
            for (size_t i = 0; i < words_; ++i) {
                const std::uint64_t meet = reached[target] ? acc[i] & arriving[i] : arriving[i];
                shrank = shrank || meet != acc[i];
                acc[i] = meet;
            }
            reached[target] = true;
            if (shrank && !queued[target]) {
                queued[target] = true;
                work.push_back(target);
            }
        }
    }
}

bool FilledSlots::onEveryPathTo(size_t node, const std::string& slot) const {
    const auto it = bitOf_.find(slot);
    if (it == bitOf_.end() || node * words_ >= in_.size()) {
        return false;
    }
    return (in_[node * words_ + it->second / 64] >> (it->second % 64)) & 1;
}

}  // namespace rosto::dialogue
