// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "large_array.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace pcl_ufm {

/** Union-find over 0..count-1 (count below 2^32); each set's representative is its
 * smallest member, so results do not depend on the order of joins. */
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : parent_(count)
  {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t
  find(std::uint32_t x)
  {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void
  join(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  LargeArray<std::uint32_t> parent_;
};

} // namespace pcl_ufm
