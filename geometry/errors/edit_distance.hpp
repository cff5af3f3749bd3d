#pragma once
/// The edit distance behind every "did you mean ...?" a loader suggests for a misspelt name.

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

namespace pushgrasp {

/// Levenshtein distance: insertions, deletions and substitutions of single bytes. O(|a| |b|)
/// time, O(|b|) memory; callers bound the lengths they compare (names in hostile files can be
/// megabytes long).
inline std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

}  // namespace pushgrasp
