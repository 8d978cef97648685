// "Did you mean": the known name nearest to one that matched none, when it is near enough to be a slip of
// the keyboard (a wrong case, a letter missing, doubled, swapped or wrong). Used for every name an author
// writes: parameters, uniforms, element and type names, classes, formats.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ppfx {

// The candidate at the smallest edit distance from wanted (insertions, deletions, substitutions and swaps of
// two neighbours, letters compared without case), if that distance is at most 1 for names of up to 4
// characters, 2 up to 8 and 3 beyond. A candidate equal to wanted but for case wins; ties go to the earlier
// candidate. wanted itself is never suggested.
std::optional<std::string> nearestName(std::string_view wanted, const std::vector<std::string>& candidates);

// " (did you mean 'X'?)" for the nearest candidate, or "" when none is near.
std::string didYouMean(std::string_view wanted, const std::vector<std::string>& candidates);

} // namespace ppfx
