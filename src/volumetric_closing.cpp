// SPDX-License-Identifier: GPL-3.0-or-later
#include "volumetric_closing.h"

#include "delaunay_cells.h"
#include "gabriel_test.h"
#include "hole_closing.h"
#include "interface_repair.h"
#include "min_cut.h"
#include "orientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pcl_ufm {

namespace {

constexpr std::uint32_t kNone = kNoCell;
/** A tetrahedron that is not a node of the cut graph. */
constexpr std::uint32_t kBeyond = 0xfffffffeu;
/** Cut-graph nodes (tetrahedra) allowed: kVolumetricCellsPerPoint per point of the
 * cloud (more than the tetrahedra at a third of the points), but past
 * kVolumetricCellsBase only kVolumetricCellsPerPointBeyond more per point, so that a
 * million-point cloud stays within its memory (about 170 bytes a node). */
constexpr std::size_t kVolumetricCellsPerPoint = 8;
constexpr std::size_t kVolumetricCellsBase = 2000000;
constexpr std::size_t kVolumetricCellsPerPointBeyond = 2;
/** A matched triangle's wish for its two tetrahedra, against the squared-size face
 * costs (about 1 for a typical face). */
constexpr double kMatchedSideWeight = 1000.0;
/** Largest cost of one face, so that flat faces (infinite size) stay finite. */
constexpr double kLargestFaceCost = 1.0e4;
/** Components with fewer triangles than 1 / kReliableComponentRatio of the largest one
 * do not tell inside from outside (their outward side is a guess). */
constexpr std::size_t kReliableComponentRatio = 100;

double
orientation(const double* p, const double* q, const double* r, const double* d)
{
  const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  const double v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const double w[3] = {d[0] - p[0], d[1] - p[1], d[2] - p[2]};
  return w[0] * (u[1] * v[2] - u[2] * v[1]) + w[1] * (u[2] * v[0] - u[0] * v[2]) +
         w[2] * (u[0] * v[1] - u[1] * v[0]);
}

/** The cut surface misses points whose tetrahedra all have one label (a noise point
 * off the surface, say). For each such point of the large regions, in point order, one
 * of its tetrahedra takes the other label: the one with the most faces on tetrahedra of
 * that label (the lowest node number among equals), so that the surface makes a dent
 * through the point. Points with no such tetrahedron (deep in one side) stay off. */
void
dentToEveryPoint(const TriangleTable& table,
                 const std::vector<std::uint8_t>& large,
                 const std::vector<std::uint32_t>& band_triangles,
                 const std::vector<std::uint32_t>& side_nodes,
                 std::vector<std::uint8_t>& outside)
{
  const std::size_t nodes = outside.size();
  // Face neighbours of each node, 4 at most (kNone: the infinite side).
  std::vector<std::uint32_t> neighbour(4 * nodes, kBeyond);
  std::vector<std::uint8_t> filled(nodes, 0);
  for (std::size_t i = 0; i < band_triangles.size(); ++i) {
    const std::uint32_t a = side_nodes[2 * i], b = side_nodes[2 * i + 1];
    // Only what is known: the infinite side is outside, a tetrahedron beyond the nodes
    // has no label.
    if (a < kBeyond && b != kBeyond && filled[a] < 4)
      neighbour[4 * a + filled[a]++] = b;
    if (b < kBeyond && a != kBeyond && filled[b] < 4)
      neighbour[4 * b + filled[b]++] = a;
  }
  // Triangles at each large point, through the band triangles.
  const std::uint32_t n = table.vertex_count;
  std::vector<std::uint32_t> offsets(n + 1, 0);
  for (const std::uint32_t t : band_triangles)
    for (int k = 0; k < 3; ++k)
      if (large[table.corners[3 * t + k]])
        ++offsets[table.corners[3 * t + k] + 1];
  for (std::uint32_t v = 0; v < n; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<std::uint32_t> at(offsets[n]);
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t i = 0; i < band_triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = table.corners[3 * band_triangles[i] + k];
        if (large[v])
          at[fill[v]++] = i;
      }
  }
  const auto label = [&outside](std::uint32_t node) {
    return node == kNone ? std::uint8_t(1) : outside[node];
  };
  std::vector<std::uint32_t> cells;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!large[v])
      continue;
    cells.clear();
    bool seen[2] = {false, false};
    for (std::uint32_t j = offsets[v]; j < offsets[v + 1]; ++j)
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t node = side_nodes[2 * at[j] + side];
        seen[label(node)] = true;
        if (node != kNone)
          cells.push_back(node);
      }
    if (seen[0] && seen[1])
      continue;
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    const std::uint8_t other = seen[1] ? 0 : 1;
    std::uint32_t best = kNone;
    int best_count = 0;
    for (const std::uint32_t cell : cells) {
      int count = 0;
      for (int k = 0; k < filled[cell]; ++k)
        count += label(neighbour[4 * cell + k]) == other ? 1 : 0;
      if (count > best_count) {
        best_count = count;
        best = cell;
      }
    }
    if (best != kNone)
      outside[best] = other;
  }
}

} // namespace

VolumetricReport
closeLargeRegionsByVolume(const TriangleTable& table,
                          const std::vector<double>& xyz,
                          const MatchingIndices& indices,
                          std::vector<std::uint8_t>& in_mesh,
                          std::vector<std::int8_t>& outward,
                          std::size_t min_region_points)
{
  outward.clear();
  VolumetricReport report;
  const std::uint32_t n = table.vertex_count;
  const std::size_t triangle_count = table.triangleCount();
  if (table.opposite.size() != 2 * triangle_count || n == 0)
    return report;

  // Open points, and their clusters (joined by Delaunay edges) that are large.
  std::vector<std::uint8_t> open(n, 0);
  for (std::uint32_t v = 0; v < n; ++v)
    open[v] = isClosedDisc(table, in_mesh, v) ? 0 : 1;
  for (const std::uint32_t v : smallComponentPoints(table, in_mesh))
    open[v] = 1;
  std::vector<std::vector<std::uint32_t>> clusters;
  {
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> cluster, stack;
    for (std::uint32_t seed = 0; seed < n; ++seed) {
      if (!open[seed] || seen[seed])
        continue;
      cluster.clear();
      stack.assign(1, seed);
      seen[seed] = 1;
      while (!stack.empty()) {
        const std::uint32_t v = stack.back();
        stack.pop_back();
        cluster.push_back(v);
        for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s)
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t w = table.corners[3 * table.vertex_triangles[s] + k];
            if (open[w] && !seen[w]) {
              seen[w] = 1;
              stack.push_back(w);
            }
          }
      }
      if (cluster.size() >= min_region_points)
        clusters.push_back(cluster);
    }
  }
  if (clusters.empty())
    return report;

  // Nodes of the cut graph: the tetrahedra at the large regions' points, numbered in the
  // order met (deterministic). A region is its cluster grown by the points that share a
  // mesh triangle with it, so that the relabelled zone meets the matched surface where
  // that surface's fans are whole. Smaller regions first, while the nodes stay within
  // the budget (memory: a region of half a million open points has millions of them).
  std::stable_sort(clusters.begin(),
                   clusters.end(),
                   [](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
                     return a.size() < b.size();
                   });
  const std::size_t budget =
      std::min(kVolumetricCellsPerPoint * std::size_t(n),
               kVolumetricCellsBase + kVolumetricCellsPerPointBeyond * std::size_t(n));
  std::vector<std::uint32_t> node(2 * triangle_count, kNone);
  std::size_t nodes = 0;
  std::vector<std::uint8_t> large(n, 0);
  std::vector<std::uint32_t> region;
  std::vector<std::uint32_t> node_names; // per node: its tetrahedron's name
  for (const std::vector<std::uint32_t>& cluster : clusters) {
    region.clear();
    for (const std::uint32_t v : cluster) {
      large[v] = 1;
      region.push_back(v);
    }
    for (const std::uint32_t v : cluster)
      for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s) {
        const std::uint32_t t = table.vertex_triangles[s];
        if (!in_mesh[t])
          continue;
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t w = table.corners[3 * t + k];
          if (!large[w]) {
            large[w] = 1;
            region.push_back(w);
          }
        }
      }
    const std::size_t nodes_before = nodes;
    for (const std::uint32_t v : region)
      for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s)
        for (int side = 0; side < 2; ++side) {
          const std::uint32_t name = cellName(table, table.vertex_triangles[s], side);
          if (name != kNone && node[name] == kNone) {
            node[name] = static_cast<std::uint32_t>(nodes++);
            node_names.push_back(name);
          }
        }
    if (nodes > budget) {
      // Over the budget: this region and the larger ones are left to the exact closing.
      for (std::size_t i = nodes_before; i < nodes; ++i)
        node[node_names[i]] = kNone;
      nodes = nodes_before;
      node_names.resize(nodes);
      for (const std::uint32_t v : region)
        large[v] = 0;
      report.skipped_regions = clusters.size() - report.regions;
      break;
    }
    ++report.regions;
    report.points += cluster.size();
  }
  if (report.regions == 0)
    return report;

  // The band: large-region points and their Delaunay neighbours. Its tetrahedra are
  // those at band points; faces at band points have both of theirs in it.
  std::vector<std::uint8_t> band(large);
  for (std::uint32_t v = 0; v < n; ++v)
    if (large[v])
      for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s)
        for (int k = 0; k < 3; ++k)
          band[table.corners[3 * table.vertex_triangles[s] + k]] = 1;

  // Outward sides of the matched triangles, from large components only.
  std::vector<std::int8_t> facing(triangle_count, 0); // +1: normal of c0 c1 c2 is outward
  {
    std::vector<std::array<std::uint32_t, 3>> oriented;
    std::vector<std::uint32_t> source;
    for (std::size_t t = 0; t < triangle_count; ++t)
      if (in_mesh[t]) {
        oriented.push_back({table.corners[3 * t], table.corners[3 * t + 1],
                            table.corners[3 * t + 2]});
        source.push_back(static_cast<std::uint32_t>(t));
      }
    const OrientationReport orientation_report = orientTriangles(oriented, xyz);
    std::vector<std::size_t> component_size(orientation_report.components, 0);
    for (const std::uint32_t c : orientation_report.component)
      ++component_size[c];
    const std::size_t largest =
        component_size.empty() ? 0
                               : *std::max_element(component_size.begin(), component_size.end());
    for (std::size_t i = 0; i < oriented.size(); ++i) {
      if (kReliableComponentRatio * component_size[orientation_report.component[i]] < largest)
        continue;
      const std::uint32_t t = source[i];
      // Same cyclic order as the ascending corners: same normal.
      const std::uint32_t* c = &table.corners[3 * t];
      const auto& o = oriented[i];
      const bool same = (o[0] == c[0] && o[1] == c[1]) || (o[0] == c[1] && o[1] == c[2]) ||
                        (o[0] == c[2] && o[1] == c[0]);
      facing[t] = same ? 1 : -1;
    }
  }

  // The typical face: median size of the matched triangles.
  double typical = 0.0;
  {
    std::vector<float> sizes;
    for (std::size_t t = 0; t < triangle_count; ++t)
      if (in_mesh[t] && std::isfinite(table.size[t]))
        sizes.push_back(table.size[t]);
    if (sizes.empty())
      for (std::size_t t = 0; t < triangle_count; ++t)
        if (std::isfinite(table.size[t]))
          sizes.push_back(table.size[t]);
    if (sizes.empty())
      return report;
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    typical = sizes[sizes.size() / 2];
  }
  if (!(typical > 0.0))
    return report;

  // The faces at band points are the graph's: a face at a large point has both its
  // tetrahedra among the nodes; a face further out may have one outside them (kBeyond),
  // and then only tells the node on its other side where the matched surface is.
  std::vector<std::uint32_t> band_triangles; // each face at a band point once
  std::vector<std::uint32_t> side_nodes;     // per band triangle: its two nodes
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!band[v])
      continue;
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s) {
      const std::uint32_t t = table.vertex_triangles[s];
      const std::uint32_t* c = &table.corners[3 * t];
      const std::uint32_t first_band = band[c[0]] ? c[0] : band[c[1]] ? c[1] : c[2];
      if (first_band != v)
        continue;
      std::uint32_t sides[2];
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t name = cellName(table, t, side);
        sides[side] = name == kNone ? kNone : node[name] == kNone ? kBeyond : node[name];
      }
      if ((sides[0] == kBeyond || sides[0] == kNone) &&
          (sides[1] == kBeyond || sides[1] == kNone))
        continue;
      band_triangles.push_back(t);
      side_nodes.push_back(sides[0]);
      side_nodes.push_back(sides[1]);
    }
  }
  report.cells = nodes;

  MinCut graph(nodes);
  for (std::size_t i = 0; i < band_triangles.size(); ++i) {
    const std::uint32_t t = band_triangles[i];
    const std::uint32_t a = side_nodes[2 * i], b = side_nodes[2 * i + 1];
    if (!in_mesh[t]) {
      const double ratio = static_cast<double>(table.size[t]) / typical;
      double cost = std::isfinite(ratio) ? std::min(ratio * ratio, kLargestFaceCost)
                                         : kLargestFaceCost;
      cost *= 1.0 - 0.25 * std::min<int>(indices.absolute(t), 2);
      // A face at a closed point beyond the regions would break its fan: as costly as
      // going against a matched triangle's side.
      const std::uint32_t* c = &table.corners[3 * t];
      for (int k = 0; k < 3; ++k)
        if (!large[c[k]] && !open[c[k]])
          cost = kMatchedSideWeight;
      const bool node_a = a < kBeyond, node_b = b < kBeyond;
      if (a == kNone && node_b)
        graph.addTerminal(b, cost, 0.0);
      else if (b == kNone && node_a)
        graph.addTerminal(a, cost, 0.0);
      else if (node_a && node_b)
        graph.addEdge(a, b, cost, cost);
    }
    if (facing[t] == 0)
      continue;
    // Which side is in front: the one whose opposite vertex the outward normal sees.
    const std::uint32_t* c = &table.corners[3 * t];
    int front = -1;
    for (int side = 0; side < 2 && front < 0; ++side) {
      const std::uint32_t d = table.opposite[2 * t + side];
      if (d == kNoOppositeVertex)
        continue;
      const double o = facing[t] * orientation(&xyz[3 * std::size_t(c[0])],
                                               &xyz[3 * std::size_t(c[1])],
                                               &xyz[3 * std::size_t(c[2])],
                                               &xyz[3 * std::size_t(d)]);
      front = o > 0.0 ? side : 1 - side;
    }
    if (front < 0)
      continue;
    const std::uint32_t outer = side_nodes[2 * i + front];
    const std::uint32_t inner = side_nodes[2 * i + 1 - front];
    if (outer < kBeyond)
      graph.addTerminal(outer, kMatchedSideWeight, 0.0);
    if (inner < kBeyond)
      graph.addTerminal(inner, 0.0, kMatchedSideWeight);
  }
  graph.solve();
  std::vector<std::uint8_t> outside(nodes);
  for (std::uint32_t i = 0; i < nodes; ++i)
    outside[i] = graph.onSourceSide(i) ? 1 : 0;
  dentToEveryPoint(table, large, band_triangles, side_nodes, outside);

  // The faces between the labels replace the triangles at the large regions' points.
  for (std::size_t i = 0; i < band_triangles.size(); ++i) {
    const std::uint32_t t = band_triangles[i];
    const std::uint32_t* c = &table.corners[3 * t];
    if (!large[c[0]] && !large[c[1]] && !large[c[2]])
      continue;
    const std::uint32_t a = side_nodes[2 * i], b = side_nodes[2 * i + 1];
    const bool out_a = a == kNone || outside[a];
    const bool out_b = b == kNone || outside[b];
    const std::uint8_t now = out_a != out_b ? 1 : 0;
    if (now && !in_mesh[t])
      ++report.added_triangles;
    if (!now && in_mesh[t])
      ++report.removed_triangles;
    in_mesh[t] = now;
  }
  report.repair_flips =
      makeInterfaceManifold(table, indices, large, node, node_names, outside, in_mesh);

  // Outward sides for the final orientation: the labels' at the faces between them, the
  // matched surface's elsewhere.
  outward = std::move(facing);
  for (std::size_t i = 0; i < band_triangles.size(); ++i) {
    const std::uint32_t t = band_triangles[i];
    const std::uint32_t* c = &table.corners[3 * t];
    if (!in_mesh[t] || !(large[c[0]] || large[c[1]] || large[c[2]]))
      continue;
    const std::uint32_t a = side_nodes[2 * i];
    const int outer = a == kNone || outside[a] ? 0 : 1;
    // The side whose opposite vertex the ascending corners' normal sees.
    const std::uint32_t d = table.opposite[2 * t + outer];
    const std::uint32_t e = table.opposite[2 * t + 1 - outer];
    const double* p0 = &xyz[3 * std::size_t(c[0])];
    const double* p1 = &xyz[3 * std::size_t(c[1])];
    const double* p2 = &xyz[3 * std::size_t(c[2])];
    const double o = d != kNoOppositeVertex
                         ? orientation(p0, p1, p2, &xyz[3 * std::size_t(d)])
                         : -orientation(p0, p1, p2, &xyz[3 * std::size_t(e)]);
    outward[t] = o > 0.0 ? 1 : o < 0.0 ? -1 : 0;
  }
  return report;
}

std::size_t
removeNonManifoldEdges(const TriangleTable& table,
                       const MatchingIndices& indices,
                       std::vector<std::uint8_t>& in_mesh)
{
  std::size_t removed = 0;
  std::vector<std::uint32_t> on_edge;
  for (std::size_t e = 0; e < table.edgeCount(); ++e) {
    on_edge.clear();
    for (std::uint32_t i = table.edge_offsets[e]; i < table.edge_offsets[e + 1]; ++i)
      if (in_mesh[table.edge_triangles[i]])
        on_edge.push_back(table.edge_triangles[i]);
    if (on_edge.size() <= 2)
      continue;
    std::sort(on_edge.begin(), on_edge.end(), [&](std::uint32_t a, std::uint32_t b) {
      const bool ma = indices.absolute(a) == 3, mb = indices.absolute(b) == 3;
      if (ma != mb)
        return mb; // unmatched first
      if (table.size[a] != table.size[b])
        return table.size[a] > table.size[b];
      return a < b;
    });
    for (std::size_t i = 0; i + 2 < on_edge.size(); ++i) {
      in_mesh[on_edge[i]] = 0;
      ++removed;
    }
  }
  return removed;
}

} // namespace pcl_ufm
