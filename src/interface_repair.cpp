// SPDX-License-Identifier: GPL-3.0-or-later
#include "interface_repair.h"

#include "delaunay_cells.h"
#include "hole_closing.h"

#include <algorithm>

namespace pcl_ufm {

std::size_t
makeInterfaceManifold(const TriangleTable& table,
                      const MatchingIndices& indices,
                      const std::vector<std::uint8_t>& large,
                      const std::vector<std::uint32_t>& node,
                      const std::vector<std::uint32_t>& node_names,
                      std::vector<std::uint8_t>& outside,
                      std::vector<std::uint8_t>& in_mesh)
{
  const std::uint32_t n = table.vertex_count;
  std::vector<std::uint32_t> queue;
  std::vector<std::uint8_t> queued(n, 0);
  for (std::uint32_t v = 0; v < n; ++v)
    if (large[v] && !isClosedDisc(table, in_mesh, v)) {
      queue.push_back(v);
      queued[v] = 1;
    }
  std::size_t flips = 0;
  std::vector<std::uint32_t> cells;
  const auto toggle = [&](std::uint32_t x) {
    std::uint32_t faces[4], corners[4];
    cellFaces(table, node_names[x], faces, corners);
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t* c = &table.corners[3 * faces[k]];
      if (large[c[0]] || large[c[1]] || large[c[2]])
        in_mesh[faces[k]] ^= 1;
    }
    outside[x] ^= 1;
  };
  const auto discs = [&](std::uint32_t x) {
    std::uint32_t faces[4], corners[4];
    cellFaces(table, node_names[x], faces, corners);
    int count = 0;
    for (int k = 0; k < 4; ++k)
      count += isClosedDisc(table, in_mesh, corners[k]) ? 1 : 0;
    return count;
  };
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t v = queue[head];
    queued[v] = 0;
    if (isClosedDisc(table, in_mesh, v))
      continue;
    cells.clear();
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s)
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t name = cellName(table, table.vertex_triangles[s], side);
        if (name != kNoCell && node[name] != kNoCell)
          cells.push_back(node[name]);
      }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    std::uint32_t best = kNoCell;
    int best_gain = 0;
    int best_matched = 0;
    for (const std::uint32_t x : cells) {
      const int before = discs(x);
      toggle(x);
      const int gain = discs(x) - before;
      toggle(x);
      if (gain <= 0)
        continue;
      std::uint32_t faces[4], corners[4];
      cellFaces(table, node_names[x], faces, corners);
      int matched = 0;
      for (int k = 0; k < 4; ++k)
        matched += indices.absolute(faces[k]) == 3 ? 1 : 0;
      if (gain > best_gain || (gain == best_gain && matched < best_matched)) {
        best = x;
        best_gain = gain;
        best_matched = matched;
      }
    }
    if (best == kNoCell)
      continue;
    toggle(best);
    ++flips;
    std::uint32_t faces[4], corners[4];
    cellFaces(table, node_names[best], faces, corners);
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t w = corners[k];
      if (large[w] && !queued[w] && !isClosedDisc(table, in_mesh, w)) {
        queue.push_back(w);
        queued[w] = 1;
      }
    }
  }
  return flips;
}

} // namespace pcl_ufm
