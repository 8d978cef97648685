#include "base/NearName.h"

#include <algorithm>
#include <cctype>

namespace ppfx {

namespace {

char lower(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// Optimal string alignment distance without case (Damerau-Levenshtein where no substring is edited twice).
std::size_t editDistance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) {
        prev[j] = j;
    }
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
            }
        }
        prev2.swap(prev);
        prev.swap(cur);
    }
    return prev[m];
}

std::size_t allowedDistance(std::size_t length) {
    return length <= 4 ? 1 : length <= 8 ? 2 : 3;
}

} // namespace

std::optional<std::string> nearestName(std::string_view wanted, const std::vector<std::string>& candidates) {
    // Names hundreds of characters long are no typos; the distance table is quadratic.
    constexpr std::size_t kLongest = 256;
    if (wanted.empty() || wanted.size() > kLongest) {
        return std::nullopt;
    }
    const std::string* best = nullptr;
    std::size_t bestDistance = allowedDistance(wanted.size()) + 1;
    for (const std::string& c : candidates) {
        if (c == wanted || c.size() > kLongest) {
            continue;
        }
        const std::size_t d = editDistance(wanted, c);
        const bool caseOnly = d == 0;
        if (caseOnly) {
            return c;
        }
        if (d < bestDistance) {
            best = &c;
            bestDistance = d;
        }
    }
    return best != nullptr ? std::optional<std::string>(*best) : std::nullopt;
}

std::string didYouMean(std::string_view wanted, const std::vector<std::string>& candidates) {
    const std::optional<std::string> n = nearestName(wanted, candidates);
    return n ? " (did you mean '" + *n + "'?)" : std::string();
}

} // namespace ppfx
