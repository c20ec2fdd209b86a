// Did-you-mean suggestions for misspelt keys, kinds, module names and enum values.
//
// nearest() returns the candidate closest to a word by edit distance (insertions, deletions,
// substitutions and swaps of neighbouring letters, ignoring case), but only when it is close enough
// to be a plausible typo: a wild guess is worse than no suggestion.
//
//   nearest("inptus", {"name", "kind", "inputs"});   // "inputs"
//   nearest("zzz",    {"name", "kind", "inputs"});   // nullopt
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfc::manifest {

// Edit distance (optimal string alignment) between two words, compared case-insensitively.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate if its distance is at most max(1, (|word| + 1) / 3) (0 for words under 3
// letters), ties going to the first; failing that, the first candidate that starts with a word of 3 or
// more letters.
std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sfc::manifest
