// SPDX-License-Identifier: GPL-3.0-or-later
#include "usable_points.h"

#include "spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace pcl_ufm {

namespace {

const float*
pointAt(const PointView& points, std::size_t index)
{
  return reinterpret_cast<const float*>(reinterpret_cast<const char*>(points.xyz) +
                                        index * points.stride_bytes);
}

} // namespace

bool
collectUsablePoints(const PointView& points,
                    const std::vector<int>* indices,
                    UsablePoints& usable,
                    std::string& error)
{
  usable = UsablePoints();
  const std::size_t considered = indices ? indices->size() : points.count;
  usable.input_points = considered;

  std::vector<std::uint32_t> finite;
  finite.reserve(considered);
  if (indices) {
    std::vector<char> seen(points.count, 0);
    for (const int index : *indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= points.count) {
        error = "index " + std::to_string(index) + " is outside the cloud of " +
                std::to_string(points.count) + " points";
        return false;
      }
      if (seen[index]) {
        error = "index " + std::to_string(index) + " is given twice";
        return false;
      }
      seen[index] = 1;
    }
  }
  for (std::size_t k = 0; k < considered; ++k) {
    const std::size_t index = indices ? static_cast<std::size_t>((*indices)[k]) : k;
    const float* p = pointAt(points, index);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
      finite.push_back(static_cast<std::uint32_t>(index));
    else
      ++usable.skipped_points;
  }

  // Exact duplicates: CGAL keeps one index for them, whichever it visits last, so merge
  // them here into the lowest input index. Sorting by (x, y, z, index) puts each group
  // together with its lowest index first.
  auto less_point = [&](std::uint32_t a, std::uint32_t b) {
    const float* pa = pointAt(points, a);
    const float* pb = pointAt(points, b);
    for (int c = 0; c < 3; ++c)
      if (pa[c] != pb[c])
        return pa[c] < pb[c];
    return a < b;
  };
  std::vector<std::uint32_t> by_position = finite;
  std::sort(by_position.begin(), by_position.end(), less_point);
  std::vector<char> is_duplicate_of_earlier(points.count, 0);
  for (std::size_t k = 1; k < by_position.size(); ++k) {
    const float* prev = pointAt(points, by_position[k - 1]);
    const float* cur = pointAt(points, by_position[k]);
    // == on floats: -0.0f and 0.0f are the same point, as CGAL sees them.
    if (prev[0] == cur[0] && prev[1] == cur[1] && prev[2] == cur[2])
      is_duplicate_of_earlier[by_position[k]] = 1;
  }
  by_position.clear();
  by_position.shrink_to_fit();

  usable.source_index.reserve(finite.size());
  for (const std::uint32_t index : finite) {
    if (is_duplicate_of_earlier[index])
      ++usable.merged_points;
    else
      usable.source_index.push_back(index);
  }
  std::vector<double> xyz(3 * usable.source_index.size());
  for (std::size_t i = 0; i < usable.source_index.size(); ++i) {
    const float* p = pointAt(points, usable.source_index[i]);
    xyz[3 * i + 0] = p[0];
    xyz[3 * i + 1] = p[1];
    xyz[3 * i + 2] = p[2];
  }
  // The algorithm numbers the points along a Morton curve: neighbours in space are
  // near in every per-point and per-triangle array (a quarter of the time at 300k
  // points, in cache misses), and every tie-break by number, so the mesh, depends on
  // the positions alone, not on the order of the cloud.
  const std::vector<std::uint32_t> order = mortonOrder(xyz);
  std::vector<std::uint32_t> source_index(order.size());
  usable.xyz.resize(xyz.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    source_index[i] = usable.source_index[order[i]];
    for (int c = 0; c < 3; ++c)
      usable.xyz[3 * i + c] = xyz[3 * order[i] + c];
  }
  usable.source_index.swap(source_index);
  return true;
}

} // namespace pcl_ufm
