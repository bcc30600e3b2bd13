// SPDX-License-Identifier: GPL-3.0-or-later
#include "closing/surface_points.h"

#include "support/chunked_counts.h"
#include "support/disjoint_sets.h"
#include "support/ordered_blocks.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace pcl_ufm {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

/** The link of \a v in the mesh: the other two corners of each mesh triangle at v. */
void
collectLink(const TriangleTable& table,
            const std::vector<std::uint8_t>& in_mesh,
            std::uint32_t v,
            std::vector<std::pair<std::uint32_t, std::uint32_t>>& link)
{
  link.clear();
  forEachMeshTriangleAt(
      table, in_mesh, v, [&link](std::uint32_t, std::uint32_t a, std::uint32_t b) {
        link.emplace_back(a, b);
      });
}

/** Points whose component (by the first mesh triangle at each point, kNone for none)
 * holds fewer than 1 / kSmallComponentRatio of the largest one's points; the triangles
 * are numbered among the mesh's, 0..mesh_count-1. */
std::vector<std::uint32_t>
smallOnes(ConcurrentDisjointSets& components,
          const LargeArray<std::uint32_t>& first_triangle,
          std::size_t mesh_count)
{
  const auto n = static_cast<std::uint32_t>(first_triangle.size());
  LargeArray<std::uint32_t> points_in(mesh_count, 0);
  LargeArray<std::uint32_t> component_of_point(n, kNone);
  std::uint32_t largest = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (first_triangle[v] != kNone) {
      component_of_point[v] = components.find(first_triangle[v]);
      largest = std::max(largest, ++points_in[component_of_point[v]]);
    }
  std::vector<std::uint32_t> small;
  for (std::uint32_t v = 0; v < n; ++v)
    if (component_of_point[v] != kNone &&
        points_in[component_of_point[v]] * kSmallComponentRatio < largest)
      small.push_back(v);
  return small;
}

/** Points checked with one set of scratch in surfacePoints. */
constexpr std::size_t kPointsPerChunk = 4096;

/** For point \a v with the mesh triangles \a triangles (mesh numbers, ascending;
 * \a mesh_triangles maps them to the table's): whether its link is one cycle; appends
 * to \a pairs the pairs of its triangles on an edge (v, w) with w > v (each edge once),
 * to be joined. \a link and \a ends are scratch. */
bool
checkPointFan(const TriangleTable& table,
              const LargeArray<std::uint32_t>& mesh_triangles,
              std::uint32_t v,
              const std::uint32_t* triangles,
              std::uint32_t count,
              std::vector<std::pair<std::uint32_t, std::uint32_t>>& link,
              std::vector<std::uint32_t>& ends,
              std::vector<std::uint32_t>& pairs)
{
  link.clear();
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t a, b;
    table.otherCorners(mesh_triangles[triangles[i]], v, a, b);
    link.emplace_back(a, b);
  }
  for (std::size_t i = 1; i < link.size(); ++i)
    for (const std::uint32_t w : {link[i].first, link[i].second}) {
      if (w < v)
        continue;
      for (std::size_t j = 0; j < i; ++j)
        if (link[j].first == w || link[j].second == w) {
          pairs.push_back(triangles[i]);
          pairs.push_back(triangles[j]);
          break;
        }
    }
  return isOneCycle(link, ends);
}

} // namespace

namespace {

/** isOneCycle on \a count link edges, \a ends scratch of 2 \a count entries. */
bool
isOneCycle(const std::pair<std::uint32_t, std::uint32_t>* link,
           std::size_t count,
           std::uint32_t* ends)
{
  if (count < 3)
    return false;
  for (std::size_t i = 0; i < count; ++i) {
    ends[2 * i] = link[i].first;
    ends[2 * i + 1] = link[i].second;
  }
  std::sort(ends, ends + 2 * count);
  // Every node of a cycle has degree exactly 2, and there are as many nodes as edges.
  for (std::size_t i = 0; i < 2 * count; i += 2)
    if (ends[i] != ends[i + 1] || (i + 2 < 2 * count && ends[i + 2] == ends[i]))
      return false;
  // Connected: walk from the first edge. Every node has two edges, so the walk goes on
  // by the node's other edge until it is back at the first one.
  std::uint32_t node = link[0].second;
  std::size_t edge = 0, walked = 1;
  while (true) {
    std::size_t next = count;
    for (std::size_t i = 0; i < count; ++i)
      if (i != edge && (link[i].first == node || link[i].second == node)) {
        next = i;
        break;
      }
    if (next == 0 || next == count)
      break;
    ++walked;
    edge = next;
    node = link[next].first == node ? link[next].second : link[next].first;
  }
  return walked == count;
}

} // namespace

bool
isOneCycle(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& link,
           std::vector<std::uint32_t>& ends)
{
  ends.resize(2 * link.size());
  return isOneCycle(link.data(), link.size(), ends.data());
}

std::vector<std::uint32_t>
cycleOrder(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& link)
{
  std::vector<std::uint32_t> ends;
  if (!isOneCycle(link, ends))
    return {};
  // One cycle: from each node the walk goes on by its other edge.
  std::vector<std::uint32_t> order{link[0].first};
  std::size_t edge = 0;
  for (std::uint32_t node = link[0].second; node != order[0];) {
    order.push_back(node);
    std::size_t next = 0;
    while (next == edge || (link[next].first != node && link[next].second != node))
      ++next;
    edge = next;
    node = link[next].first == node ? link[next].second : link[next].first;
  }
  return order;
}

bool
isClosedDisc(const TriangleTable& table,
             const std::vector<std::uint8_t>& in_mesh,
             std::uint32_t v)
{
  // Called for every point of a region: the link on the stack where it fits (a point
  // has a few dozen triangles), so that no scratch outlives the call.
  constexpr std::size_t kStackLink = 96;
  std::array<std::pair<std::uint32_t, std::uint32_t>, kStackLink> link;
  std::array<std::uint32_t, 2 * kStackLink> ends;
  std::size_t count = 0;
  bool fits = true;
  forEachMeshTriangleAt(
      table, in_mesh, v, [&](std::uint32_t, std::uint32_t a, std::uint32_t b) {
        if (count < kStackLink)
          link[count] = {a, b};
        else
          fits = false;
        ++count;
      });
  if (fits)
    return isOneCycle(link.data(), count, ends.data());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> long_link;
  std::vector<std::uint32_t> long_ends;
  collectLink(table, in_mesh, v, long_link);
  return isOneCycle(long_link, long_ends);
}

SurfacePoints
surfacePoints(const TriangleTable& table,
              const std::vector<std::uint8_t>& in_mesh,
              unsigned int threads)
{
  const std::uint32_t n = table.vertex_count;
  const std::size_t triangle_count = table.triangleCount();
  SurfacePoints result;
  result.closed.assign(n, 0);
  result.small.assign(n, 0);
  // The mesh triangles at each point, ascending (as in the point's Delaunay list), from
  // passes over the triangles: reading in_mesh through every point's Delaunay list
  // instead misses the cache at nearly every one of the dozens of triangles per point.
  // They are numbered among the mesh's own (in the order of the table), so that the
  // components below need arrays of the mesh's size, not the table's (6 times larger).
  // Every pass is on the threads: the mesh triangles listed in ordered blocks, then
  // sorted into the points' lists by a stable counting sort. Huge-page arrays: this
  // runs a dozen times in a closing, each time on fresh memory.
  const unsigned int workers = std::max(1u, threads);
  const LargeArray<std::uint32_t> mesh_triangles = // mesh number -> triangle
      joinBlocks(collectInOrderedBlocks<LargeArray<std::uint32_t>>(
          triangle_count,
          std::min<std::size_t>(workers, triangle_count / 65536 + 1),
          [&in_mesh](std::size_t t, LargeArray<std::uint32_t>& out) {
            if (in_mesh[t])
              out.push_back(static_cast<std::uint32_t>(t));
          }));
  const auto mesh_count = static_cast<std::uint32_t>(mesh_triangles.size());
  LargeArray<std::uint32_t> offsets;
  LargeArray<std::uint32_t> at; // mesh numbers
  {
    ChunkedCounts counts(mesh_count, n, workers, [&](std::size_t m, auto add) {
      for (int k = 0; k < 3; ++k)
        add(table.corners[3 * std::size_t(mesh_triangles[m]) + k]);
    });
    counts.starts(offsets);
    at.resize(offsets[n]);
    counts.scatter([&](std::size_t m, auto slot) {
      for (int k = 0; k < 3; ++k)
        at[slot(table.corners[3 * std::size_t(mesh_triangles[m]) + k])] =
            static_cast<std::uint32_t>(m);
    });
  }
  // Per point, on the threads: whether its link is one cycle, and the pairs of its
  // triangles to join, joined there (the components and their smallest members do not
  // depend on the order of the joins).
  LargeArray<std::uint32_t> first_triangle(n, kNone);
  ConcurrentDisjointSets components(mesh_count);
  const std::int64_t chunks = static_cast<std::int64_t>(
      (std::size_t(n) + kPointsPerChunk - 1) / kPointsPerChunk);
#pragma omp parallel num_threads(static_cast <int>(std::max(1u, threads)))
  {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> link;
    std::vector<std::uint32_t> ends, pairs;
#pragma omp for schedule(static, 1)
    for (std::int64_t chunk = 0; chunk < chunks; ++chunk) {
      const auto end = static_cast<std::uint32_t>(
          std::min<std::size_t>(n, (std::size_t(chunk) + 1) * kPointsPerChunk));
      for (auto v = static_cast<std::uint32_t>(chunk * kPointsPerChunk); v < end; ++v) {
        const std::uint32_t count = offsets[v + 1] - offsets[v];
        if (count == 0)
          continue;
        first_triangle[v] = at[offsets[v]];
        result.closed[v] =
            checkPointFan(
                table, mesh_triangles, v, &at[offsets[v]], count, link, ends, pairs)
                ? 1
                : 0;
      }
      // Components of mesh triangles joined across edges.
      for (std::size_t i = 0; i < pairs.size(); i += 2)
        components.join(pairs[i], pairs[i + 1]);
      pairs.clear();
    }
  }
  for (const std::uint32_t v : smallOnes(components, first_triangle, mesh_count)) {
    result.small[v] = 1;
    ++result.small_count;
  }
  return result;
}

std::vector<std::uint32_t>
sortedLinkEnds(const TriangleTable& table,
               const std::vector<std::uint8_t>& in_mesh,
               std::uint32_t v)
{
  std::vector<std::uint32_t> ends;
  forEachMeshTriangleAt(
      table, in_mesh, v, [&ends](std::uint32_t, std::uint32_t a, std::uint32_t b) {
        ends.push_back(a);
        ends.push_back(b);
      });
  std::sort(ends.begin(), ends.end());
  return ends;
}

std::vector<std::uint32_t>
unclosedPoints(const TriangleTable& table, const std::vector<std::uint8_t>& in_mesh)
{
  return unclosedPoints(surfacePoints(table, in_mesh));
}

std::vector<std::uint32_t>
unclosedPoints(const SurfacePoints& surface)
{
  std::vector<std::uint32_t> unclosed;
  for (std::uint32_t v = 0; v < surface.closed.size(); ++v)
    if (!surface.closed[v])
      unclosed.push_back(v);
  return unclosed;
}

} // namespace pcl_ufm
