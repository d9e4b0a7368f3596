// Edit distance (optimal string alignment, three-row dynamic programme) and the typo rule.
#include "text/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace chanfrac::text {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // d[i][j] = distance of a[0, i) and b[0, j); rows i - 2, i - 1 and i are kept.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), prev(n + 1), cur(n + 1);
  std::iota(prev.begin(), prev.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        cur[j] = std::min(cur[j], before[j - 2] + 1);  // neighbours swapped
      }
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[n];
}

std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates) {
  if (word.empty()) return std::nullopt;
  if (std::find(candidates.begin(), candidates.end(), word) != candidates.end()) return std::nullopt;
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  if (best) return best;
  // An abbreviation: the start of exactly one candidate.
  if (word.size() < 3) return std::nullopt;
  std::optional<std::string> prefix_of;
  for (const std::string& c : candidates) {
    if (c.size() > word.size() && std::string_view(c).substr(0, word.size()) == word) {
      if (prefix_of) return std::nullopt;  // ambiguous
      prefix_of = c;
    }
  }
  return prefix_of;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const auto c = closest(word, candidates);
  return c ? " (did you mean '" + *c + "'?)" : std::string{};
}

}  // namespace chanfrac::text
