#pragma once
// Ids gathered from the voxel lists of a region come with many repeats (an
// object is filed in every voxel it crosses); sorting them all costs
// n log n where marking them in a bitmap and reading it back costs n plus
// a word per 64 ids. Same result as std::sort then std::unique.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace penumbra {

/// Sorts `ids` (non-negative) ascending and drops repeats.
inline void sortUnique(std::vector<int>& ids) {
  if (ids.size() < 64) {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return;
  }
  const int largest = *std::max_element(ids.begin(), ids.end());
  std::vector<std::uint64_t> marks(static_cast<std::size_t>(largest) / 64 + 1, 0);
  for (int id : ids) marks[static_cast<std::size_t>(id) >> 6] |= std::uint64_t{1} << (id & 63);
  ids.clear();
  for (std::size_t w = 0; w < marks.size(); ++w)
    for (std::uint64_t bits = marks[w]; bits; bits &= bits - 1)
      ids.push_back(static_cast<int>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
}

}  // namespace penumbra
