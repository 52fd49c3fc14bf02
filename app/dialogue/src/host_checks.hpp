#pragma once

// The validator's checks of what a script says about its host (validator.cpp runs them): the
// call nodes, the values and lists they receive against the demo data.

#include <set>
#include <string>
#include <vector>

#include "rosto/dialogue/placeholders.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue::host_checks {

// A call's node: its ways on, and its demo answers' outcomes.
void checkCall(const Script& s, const Node& n, const std::string& where,
               std::vector<Diagnostic>& out);
// `p`, received by `calls`: every demo answer's value fits its format; each bad value told
// once (`told` keeps what was), at the first sentence that writes it.
void checkReceived(const Script& s, const Placeholder& p, const std::string& written,
                   const Position& at, const std::vector<const Call*>& calls,
                   std::set<std::string>& told, std::vector<Diagnostic>& out);
// Each list's item template, and the demo data's items against it.
void checkLists(const Script& s, std::vector<Diagnostic>& out);

}  // namespace rosto::dialogue::host_checks
