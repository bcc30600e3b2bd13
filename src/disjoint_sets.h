// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

namespace pcl_ufm {

/** Union-find over 0..count-1; each set's representative is its smallest member, so
 * results do not depend on the order of joins. */
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : parent_(count)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t
  find(std::size_t x)
  {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void
  join(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

} // namespace pcl_ufm
