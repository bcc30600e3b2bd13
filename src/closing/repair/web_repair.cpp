// SPDX-License-Identifier: GPL-3.0-or-later
#include "closing/repair/web_repair.h"

#include "closing/exact/hole_closing.h"
#include "closing/repair/polygon_cap.h"
#include "closing/surface_points.h"
#include "support/disjoint_sets.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>

namespace pcl_ufm {

namespace {

double
distance(const std::vector<double>& xyz, std::uint32_t u, std::uint32_t v)
{
  const double dx = xyz[3 * u] - xyz[3 * v], dy = xyz[3 * u + 1] - xyz[3 * v + 1],
               dz = xyz[3 * u + 2] - xyz[3 * v + 2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/** Shortest paths over the mesh edges that are not long, from one point, bounded: the
 * scratch of one thread. */
class DetourSearch {
 public:
  DetourSearch(const TriangleTable& table,
               const std::vector<double>& xyz,
               const std::vector<std::uint8_t>& in_mesh,
               const std::vector<float>& spacing)
  : table_(table)
  , xyz_(xyz)
  , in_mesh_(in_mesh)
  , spacing_(spacing)
  , distance_(table.vertex_count, std::numeric_limits<double>::infinity())
  {}

  /** Whether a path of mesh edges that are not long joins \a from to \a to within
   * \a limit. A* search: a point is taken by its distance from \a from plus its
   * straight distance to \a to, which no path beats, and a point whose sum exceeds
   * the limit is never reached. So the search covers an ellipse around the two ends
   * instead of a disc of the limit around one (a quarter of the points: a long web's
   * search spans much of the mesh), with the same answer. */
  bool
  joins(std::uint32_t from, std::uint32_t to, double limit)
  {
    struct Entry {
      double estimate; // of the whole path through the point
      double d;        // from \a from to the point
      std::uint32_t v;
      bool
      operator>(const Entry& other) const
      {
        return estimate > other.estimate;
      }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    const auto reach = [&](std::uint32_t v, double d) {
      if (d < distance_[v]) {
        const double estimate = d + distance(xyz_, v, to);
        if (!(estimate <= limit))
          return;
        if (distance_[v] == std::numeric_limits<double>::infinity())
          touched_.push_back(v);
        distance_[v] = d;
        queue.push({estimate, d, v});
      }
    };
    reach(from, 0.0);
    bool found = false;
    while (!queue.empty() && !found) {
      // Plain variables, not a structured binding: the lambda below captures them,
      // which C++17 allows only for variables.
      const double d = queue.top().d;
      const std::uint32_t v = queue.top().v;
      queue.pop();
      if (d > distance_[v])
        continue; // reached again on a shorter path since
      if (v == to) {
        found = true;
        break;
      }
      forEachMeshTriangleAt(
          table_, in_mesh_, v, [&](std::uint32_t, std::uint32_t a, std::uint32_t b) {
            for (const std::uint32_t w : {a, b}) {
              const double length = distance(xyz_, v, w);
              const double through = d + length;
              if (through <= limit && !isLongEdge(length, spacing_[v], spacing_[w]))
                reach(w, through);
            }
          });
    }
    for (const std::uint32_t v : touched_)
      distance_[v] = std::numeric_limits<double>::infinity();
    touched_.clear();
    return found;
  }

 private:
  const TriangleTable& table_;
  const std::vector<double>& xyz_;
  const std::vector<std::uint8_t>& in_mesh_;
  const std::vector<float>& spacing_;
  std::vector<double> distance_;
  std::vector<std::uint32_t> touched_;
};

/** Whether every mesh triangle at \a v has a web edge at v (\a web_edge per edge): v is
 * the tip of a sail, on the surface only by webs. */
bool
isSailTip(const TriangleTable& table,
          const std::vector<std::uint8_t>& in_mesh,
          const std::vector<std::uint8_t>& web_edge,
          std::uint32_t v)
{
  bool any = false, all = true;
  forEachMeshTriangleAt(
      table, in_mesh, v, [&](std::uint32_t t, std::uint32_t, std::uint32_t) {
        any = true;
        bool web = false;
        for (int j = 0; j < 3; ++j) {
          const std::uint32_t e = table.triangle_edges[3 * std::size_t(t) + j];
          web = web || (web_edge[e] && (table.edge_vertices[2 * e] == v ||
                                        table.edge_vertices[2 * e + 1] == v));
        }
        all = all && web;
      });
  return any && all;
}

/** The second try of repairWebs for the regions without a fill that hold strays:
 * isolated points, or the tips of sails (isSailTip: points that only webs put on the
 * surface, between the layers of overlapping scans, say). Those points' triangles
 * leave the mesh and the rest of the region is solved again; where it has no solution,
 * the triangles come back. */
void
leaveOutStrays(const TriangleTable& table,
               const std::vector<double>& xyz,
               const MatchingIndices& indices,
               const std::vector<float>& spacing,
               const std::vector<std::uint8_t>& web_edge,
               const std::vector<std::vector<std::uint32_t>>& regions,
               const std::vector<std::uint8_t>& solved,
               const ClosingLimits& limits,
               std::vector<std::uint8_t>& in_mesh,
               WebRepairReport& report)
{
  std::vector<std::vector<std::uint32_t>> rest, strays;
  std::vector<std::vector<std::uint32_t>> taken; // per region: the triangles taken out
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (solved[r])
      continue;
    std::vector<std::uint32_t> isolated, others;
    for (const std::uint32_t v : regions[r])
      (isIsolatedPoint(table, xyz, spacing, v) || isSailTip(table, in_mesh, web_edge, v)
           ? isolated
           : others)
          .push_back(v);
    if (isolated.empty() || others.empty())
      continue;
    taken.emplace_back();
    for (const std::uint32_t v : isolated)
      forEachMeshTriangleAt(
          table, in_mesh, v, [&](std::uint32_t t, std::uint32_t, std::uint32_t) {
            taken.back().push_back(t);
          });
    for (const std::uint32_t t : taken.back())
      in_mesh[t] = 0;
    rest.push_back(std::move(others));
    strays.push_back(std::move(isolated));
  }
  if (rest.empty())
    return;
  std::size_t added = 0, removed = 0;
  const std::vector<std::uint8_t> again = recloseRegions(
      table, indices, in_mesh, rest, limits, kWebRepairGrowth, added, removed);
  for (std::size_t r = 0; r < rest.size(); ++r) {
    if (again[r]) {
      ++report.repaired_regions;
      report.strays.insert(report.strays.end(), strays[r].begin(), strays[r].end());
      continue;
    }
    for (const std::uint32_t t : taken[r])
      in_mesh[t] = 1;
  }
  // Where the rest has no fill either, each sail still goes on its own: its tip leaves
  // and its rim is closed anew, without a web (leaveOutSailTip).
  for (std::size_t r = 0; r < rest.size(); ++r)
    if (!again[r])
      for (const std::uint32_t v : strays[r])
        if (isSailTip(table, in_mesh, web_edge, v) &&
            leaveOutSailTip(table, indices, limits, v, in_mesh, added, removed))
          report.strays.push_back(v);
  // What the kept regions changed: their fills, and the stray triangles taken out.
  report.added_triangles += added;
  report.removed_triangles += removed;
  for (std::size_t r = 0; r < rest.size(); ++r)
    if (again[r])
      report.removed_triangles += taken[r].size();
  std::sort(report.strays.begin(), report.strays.end());
}

} // namespace

bool
leaveOutSailTip(const TriangleTable& table,
                const MatchingIndices& indices,
                const ClosingLimits& limits,
                std::uint32_t v,
                std::vector<std::uint8_t>& in_mesh,
                std::size_t& added,
                std::size_t& removed)
{
  std::vector<std::uint32_t> fan;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link;
  forEachMeshTriangleAt(
      table, in_mesh, v, [&](std::uint32_t t, std::uint32_t a, std::uint32_t b) {
        fan.push_back(t);
        link.emplace_back(a, b);
      });
  const std::vector<std::uint32_t> rim = cycleOrder(link);
  if (rim.empty())
    return false;
  for (const std::uint32_t t : fan)
    in_mesh[t] = 0;
  std::vector<std::uint32_t> cap;
  if (bestCap(table, in_mesh, rim, cap, limits.allowed_triangle) < kInfeasible) {
    for (const std::uint32_t t : cap)
      in_mesh[t] = 1;
    added += cap.size();
    removed += fan.size();
    return true;
  }
  std::size_t region_added = 0, region_removed = 0;
  if (recloseRegions(table,
                     indices,
                     in_mesh,
                     {rim},
                     limits,
                     kWebRepairGrowth,
                     region_added,
                     region_removed)[0]) {
    added += region_added;
    removed += region_removed + fan.size();
    return true;
  }
  for (const std::uint32_t t : fan)
    in_mesh[t] = 1;
  return false;
}

std::vector<std::uint32_t>
findWebEdges(const TriangleTable& table,
             const std::vector<double>& xyz,
             const std::vector<std::uint8_t>& in_mesh,
             const std::vector<float>& spacing,
             unsigned int threads)
{
  // The long mesh edges, once each.
  std::vector<std::uint32_t> long_edges;
  for (std::uint32_t e = 0; e < table.edgeCount(); ++e) {
    const std::uint32_t u = table.edge_vertices[2 * e],
                        v = table.edge_vertices[2 * e + 1];
    if (!isLongEdge(distance(xyz, u, v), spacing[u], spacing[v]))
      continue;
    bool in = false;
    for (std::uint32_t i = table.edge_offsets[e]; i < table.edge_offsets[e + 1] && !in;
         ++i)
      in = in_mesh[table.edge_triangles[i]] != 0;
    if (in)
      long_edges.push_back(e);
  }
  std::vector<std::uint8_t> web(long_edges.size(), 0);
#pragma omp parallel num_threads(threads > 0 ? threads : 1)
  {
    DetourSearch search(table, xyz, in_mesh, spacing);
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(long_edges.size()); ++i) {
      const std::uint32_t e = long_edges[i];
      const std::uint32_t u = table.edge_vertices[2 * e],
                          v = table.edge_vertices[2 * e + 1];
      web[i] = search.joins(u, v, kWebDetourFactor * distance(xyz, u, v)) ? 0 : 1;
    }
  }
  std::vector<std::uint32_t> webs;
  for (std::size_t i = 0; i < long_edges.size(); ++i)
    if (web[i])
      webs.push_back(long_edges[i]);
  return webs;
}

WebRepairReport
repairWebs(const TriangleTable& table,
           const std::vector<double>& xyz,
           const MatchingIndices& indices,
           std::vector<std::uint8_t>& in_mesh,
           std::vector<std::int8_t>& outward,
           bool leave_out_strays,
           unsigned int threads)
{
  WebRepairReport report;
  const std::vector<float> spacing = localSpacing(table, xyz, threads);
  const std::vector<std::uint32_t> webs =
      findWebEdges(table, xyz, in_mesh, spacing, threads);
  report.web_edges = webs.size();
  if (webs.empty())
    return report;

  // Regions: the ends of the web edges and their mesh neighbours, joined by mesh edges
  // and by the web edges themselves (both ends of a web change together).
  const std::uint32_t n = table.vertex_count;
  std::vector<std::uint8_t> mark(n, 0);
  std::vector<std::uint32_t> points;
  for (const std::uint32_t e : webs)
    for (int k = 0; k < 2; ++k) {
      const std::uint32_t v = table.edge_vertices[2 * e + k];
      if (!mark[v]) {
        mark[v] = 1;
        points.push_back(v);
      }
    }
  // A web's end may have no mesh triangle to the points near it (the tip of a sail
  // has its triangles all to far points): its neighbours over Delaunay edges that are
  // not long come in, so that it can have a fan among them.
  const std::size_t ends = points.size();
  for (std::size_t i = 0; i < ends; ++i) {
    const std::uint32_t v = points[i];
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1];
         ++s) {
      std::uint32_t a, b;
      table.otherCorners(table.vertex_triangles[s], v, a, b);
      for (const std::uint32_t w : {a, b})
        if (!mark[w] && !isLongEdge(distance(xyz, v, w), spacing[v], spacing[w])) {
          mark[w] = 1;
          points.push_back(w);
        }
    }
  }
  appendTriangleNeighbours(table, &in_mesh, points.size(), points, mark);
  DisjointSets sets(n);
  for (std::size_t i = 0; i < ends; ++i) {
    const std::uint32_t v = points[i];
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1];
         ++s) {
      const std::uint32_t* c = &table.corners[3 * table.vertex_triangles[s]];
      for (int k = 0; k < 3; ++k)
        if (mark[c[k]] &&
            !isLongEdge(distance(xyz, v, c[k]), spacing[v], spacing[c[k]]))
          sets.join(v, c[k]);
    }
  }
  for (const std::uint32_t e : webs)
    sets.join(table.edge_vertices[2 * e], table.edge_vertices[2 * e + 1]);
  for (const std::uint32_t v : points)
    forEachMeshTriangleAt(
        table, in_mesh, v, [&](std::uint32_t, std::uint32_t a, std::uint32_t b) {
          if (mark[a])
            sets.join(v, a);
          if (mark[b])
            sets.join(v, b);
        });
  std::sort(points.begin(), points.end());
  std::vector<std::vector<std::uint32_t>> regions;
  std::vector<std::uint32_t> region_of(n, 0xffffffffu);
  for (const std::uint32_t v : points) {
    const std::uint32_t root = sets.find(v);
    if (region_of[root] == 0xffffffffu) {
      region_of[root] = static_cast<std::uint32_t>(regions.size());
      regions.emplace_back();
    }
    regions[region_of[root]].push_back(v);
  }
  report.regions = regions.size();

  const std::vector<std::uint8_t> before = in_mesh;
  ClosingLimits limits;
  limits.allow_closed_pieces = false; // the closed surface stays one piece
  // One SAT budget for every fill of the repair (a region, its strays, each sail tip),
  // so that its time is linear in the cloud however many webs there are.
  SatWork sat_work;
  sat_work.left = kWebRepairSatBaseWork + kWebRepairSatWorkPerPoint * std::size_t(n);
  limits.shared_sat_work = &sat_work;
  // A fill may keep or bring in long edges that are no webs on the surface as it was
  // (a lid's, whose ends its rim joins), never a web edge.
  const std::vector<std::uint8_t> surface = in_mesh;
  DetourSearch detours(table, xyz, surface, spacing);
  std::unordered_map<std::uint32_t, bool> joined; // per long edge: no web
  limits.allowed_triangle = [&](std::uint32_t t) {
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = table.triangle_edges[3 * std::size_t(t) + j];
      const std::uint32_t u = table.edge_vertices[2 * e],
                          v = table.edge_vertices[2 * e + 1];
      const double length = distance(xyz, u, v);
      if (!isLongEdge(length, spacing[u], spacing[v]))
        continue;
      const auto known = joined.find(e);
      const bool ok =
          known != joined.end()
              ? known->second
              : joined.emplace(e, detours.joins(u, v, kWebDetourFactor * length))
                    .first->second;
      if (!ok)
        return false;
    }
    return true;
  };
  const std::vector<std::uint8_t> solved = recloseRegions(table,
                                                          indices,
                                                          in_mesh,
                                                          regions,
                                                          limits,
                                                          kWebRepairGrowth,
                                                          report.added_triangles,
                                                          report.removed_triangles);
  report.repaired_regions =
      static_cast<std::size_t>(std::count(solved.begin(), solved.end(), 1));
  if (leave_out_strays) {
    std::vector<std::uint8_t> web_edge(table.edgeCount(), 0);
    for (const std::uint32_t e : webs)
      web_edge[e] = 1;
    leaveOutStrays(table,
                   xyz,
                   indices,
                   spacing,
                   web_edge,
                   regions,
                   solved,
                   limits,
                   in_mesh,
                   report);
  }
  if (!outward.empty())
    for (std::size_t t = 0; t < in_mesh.size(); ++t)
      if (in_mesh[t] && !before[t])
        outward[t] = 0;
  report.web_edges_left = findWebEdges(table, xyz, in_mesh, spacing, threads).size();
  return report;
}

} // namespace pcl_ufm
