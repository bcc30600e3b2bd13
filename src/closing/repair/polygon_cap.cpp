// SPDX-License-Identifier: GPL-3.0-or-later
#include "closing/repair/polygon_cap.h"

#include "delaunay/delaunay_cells.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pcl_ufm {

std::uint32_t
findTriangle(const TriangleTable& table,
             std::uint32_t a,
             std::uint32_t b,
             std::uint32_t d)
{
  std::uint32_t c[3] = {a, b, d};
  std::sort(c, c + 3);
  for (std::uint32_t s = table.vertex_offsets[c[0]]; s < table.vertex_offsets[c[0] + 1];
       ++s) {
    const std::uint32_t t = table.vertex_triangles[s];
    const std::uint32_t* k = &table.corners[3 * t];
    if (k[1] == c[1] && k[2] == c[2])
      return t;
  }
  return kNoCell;
}

bool
isMeshEdge(const TriangleTable& table,
           const std::vector<std::uint8_t>& in_mesh,
           std::uint32_t a,
           std::uint32_t b)
{
  for (std::uint32_t s = table.vertex_offsets[a]; s < table.vertex_offsets[a + 1];
       ++s) {
    const std::uint32_t t = table.vertex_triangles[s];
    const std::uint32_t* c = &table.corners[3 * t];
    if (in_mesh[t] && (c[0] == b || c[1] == b || c[2] == b))
      return true;
  }
  return false;
}

double
bestCap(const TriangleTable& table,
        const std::vector<std::uint8_t>& in_mesh,
        const std::vector<std::uint32_t>& cycle,
        std::vector<std::uint32_t>& cap,
        const std::function<bool(std::uint32_t)>& allowed)
{
  const std::size_t m = cycle.size();
  if (m < 3 || m > kLongestCappedCycle)
    return kInfeasible;
  // Inner edges (i, j not next to each other on the cycle) may not be mesh
  // edges.
  std::vector<std::uint8_t> free_diagonal(m * m, 0);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j)
      if (!(i == 0 && j == m - 1))
        free_diagonal[i * m + j] =
            isMeshEdge(table, in_mesh, cycle[i], cycle[j]) ? 0 : 1;
  const auto sideOk = [&](std::size_t i, std::size_t j) {
    return j == i + 1 || free_diagonal[i * m + j];
  };
  // cost[i][j]: the cap of the polygon cycle[i..j] closed by the side (i, j).
  std::vector<double> cost(m * m, kInfeasible);
  std::vector<std::uint32_t> apex(m * m, 0), triangle(m * m, kNoCell);
  for (std::size_t i = 0; i + 1 < m; ++i)
    cost[i * m + i + 1] = 0.0;
  for (std::size_t span = 2; span < m; ++span)
    for (std::size_t i = 0; i + span < m; ++i) {
      const std::size_t j = i + span;
      if (!(i == 0 && j == m - 1) && !free_diagonal[i * m + j])
        continue;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double below = cost[i * m + k] + cost[k * m + j];
        if (!(below < cost[i * m + j]) || !sideOk(i, k) || !sideOk(k, j))
          continue;
        const std::uint32_t t = findTriangle(table, cycle[i], cycle[k], cycle[j]);
        if (t == kNoCell || in_mesh[t] || !std::isfinite(table.size[t]) ||
            (allowed && !allowed(t)))
          continue;
        const double size = table.size[t];
        if (below + size * size < cost[i * m + j]) {
          cost[i * m + j] = below + size * size;
          apex[i * m + j] = static_cast<std::uint32_t>(k);
          triangle[i * m + j] = t;
        }
      }
    }
  const double total = cost[m - 1];
  if (!(total < kInfeasible))
    return kInfeasible;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, m - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j == i + 1)
      continue;
    cap.push_back(triangle[i * m + j]);
    stack.emplace_back(i, apex[i * m + j]);
    stack.emplace_back(apex[i * m + j], j);
  }
  return total;
}

} // namespace pcl_ufm
