// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "delaunay/triangle_table.h"
#include "matching/matching_indices.h"
#include "support/progress_reporter.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pcl_ufm {

/** A piece of a region's surface with two rims or more is a tube (closesLikeAHole
 * rejects it) when one of its chosen triangles is larger (TriangleTable::size) than
 * this many times the median of the region's fixed triangles: far larger than a step
 * between points. A band between two rims of sampled points is made of triangles of
 * the size of their neighbours'; a lid across a gap the scan never saw (a few times
 * their size) is taken as well. */
constexpr double kTubeSizeRatio = 16.0;

/** What closing did. */
struct ClosingReport {
  std::size_t regions = 0;          ///< clusters of points that were not a closed disc
  std::size_t closed_regions = 0;   ///< of them, closed
  std::size_t unclosed_regions = 0; ///< no solution within the limits
  std::size_t largest_region = 0;   ///< points in the largest region solved or tried
  std::size_t added_triangles = 0;
  std::size_t removed_triangles = 0;
  std::size_t closed_points = 0;   ///< points that were not a disc before and are now
  std::size_t unclosed_points = 0; ///< points that are still not a closed disc
  std::size_t small_component_points = 0;      ///< on small components, before
  std::size_t small_component_points_left = 0; ///< on small components, after
};

/** A SAT budget in units of work, shared by every closing given it
 * (ClosingLimits::shared_sat_work): for a stage that closes many regions one call at a
 * time. A round is charged what it did: a pass over its free triangles (plus a
 * constant), and as much again per clause learnt (about one per conflict). So many
 * small regions cost little, and one that does not converge cannot take the budget of
 * all the others (charged their whole conflict limit, the first region of the dragon's
 * web repair that did not converge took 199 of its 202 rounds, in 0.7 s). */
struct SatWork {
  std::size_t left = 0;
};

/** Bounds on the exact search, so that closing ends in time linear in the cloud. */
struct ClosingLimits {
  int growth_steps = 6; ///< rings added to a region without a solution
  /** A cluster of open points larger than this is closed in pieces: balls of this many
   * points (breadth first from the lowest point left), one after the other. */
  std::size_t piece_points = 300;
  /** Free triangles above which a region is not backtracked (the SAT solver takes it).
   */
  std::size_t region_triangles = 4000;
  /** Backtracking steps per attempt before the SAT solver takes the
   * region. A region the backtracking solves at all takes it a few hundred steps (on
   * the noisy Igea 100k: 155 at the median, 572 at the 90th percentile); one it gives
   * up on burns the whole attempt (20,000 steps, 6.5 ms) before the solver closes it
   * in one or two. */
  std::size_t sat_search_nodes = 2000;
  /** Backtracking steps over the whole closing, so that its time is linear in the cloud
   * even when most of it is open: search_base_nodes + search_nodes_per_point times the
   * points. */
  std::size_t search_base_nodes = 1000000;
  std::size_t search_nodes_per_point = 20;
  /** Free triangles above which a region is not tried at all; regions
   * past region_triangles or sat_search_nodes go to the SAT solver. */
  std::size_t sat_region_triangles = 20000;
  std::size_t sat_rounds = 100; ///< solve, cut two-fan points, solve again
  /** Clauses the solver learns (about one per conflict) over one instance's rounds,
   * times its free triangles: a larger instance gets fewer conflicts. */
  std::size_t sat_region_work = 100000000;
  std::size_t sat_total_rounds = 300; ///< over the whole closing
  std::size_t sat_conflicts = 50000;  ///< solver conflicts per round
  /** Solver conflicts over the whole closing, so that its time is linear in the cloud
   * (a round is charged its full limit): sat_base_conflicts + sat_conflicts_per_point
   * times the points, unless sat_total_conflicts is set. */
  std::size_t sat_base_conflicts = 100000;
  std::size_t sat_conflicts_per_point = 100;
  std::size_t sat_total_conflicts = 0;
  /** Where set, the SAT rounds are charged to it instead (SatWork), and
   * sat_total_rounds and the conflict budget above are not read. */
  SatWork* shared_sat_work = nullptr;
  /** The genus a piece of the surface at a region may have (unless it is a whole closed
   * surface): 0, a hole is filled by a disc. The last passes of the closing allow more
   * where a disc was not found (closeSurface). */
  std::size_t allowed_genus = 0;
  /** Where set, a Delaunay triangle it rejects is never chosen (recloseRegions keeps
   * long edges out this way). */
  std::function<bool(std::uint32_t)> allowed_triangle;
  /** A piece of the region's surface may be a whole closed surface (a small object of
   * its own, or the region's fixed ring closed on itself). false: never (a region of a
   * surface closed already is solved again as part of it, not cut off from it). */
  bool allow_closed_pieces = true;
};

/** Closes the holes the matching left (docs/METHOD.md section 10.2). A point is good
 * when its mesh triangles form one closed fan (disc). Each connected cluster of points
 * that are not good becomes a small exact problem: choose Delaunay triangles with all
 * corners in the region so that every edge of the region lies in 0 or 2 triangles and
 * every point's triangles form one disc, the triangles outside the region fixed.
 * Choices follow the UFM preference (larger M_f, then smaller size) by backtracking; a
 * region without a solution grows by one ring of points and is tried again. Only
 * Delaunay triangles are ever added, so no self-intersection can arise. A region's
 * solution must add no handle (beyond ClosingLimits::allowed_genus) and no separate
 * bubble, nor join two rims by a tube of triangles far larger than their neighbours
 * (kTubeSizeRatio) where no handle is allowed; a cluster over
 * ClosingLimits::piece_points is closed in pieces.
 *
 * \param in_mesh per triangle, 1 when in the mesh; updated
 * \param progress told the fraction of points scanned for clusters; when it answers
 *                 false, closing stops (the mesh is then left partly closed)
 * \param threads  for the whole-mesh checks of the points before and after; the
 *                 result does not depend on it */
ClosingReport
closeHoles(const TriangleTable& table,
           const MatchingIndices& indices,
           std::vector<std::uint8_t>& in_mesh,
           const ClosingLimits& limits = ClosingLimits(),
           const StageProgress& progress = {},
           unsigned int threads = 1);

/** Solves each of \a regions anew as closeHoles solves a cluster (the Delaunay
 * triangles with every corner in the region are free, the mesh triangles with a corner
 * beyond it fixed), growing it by one ring of mesh neighbours at a time, up to \a
 * growth times, while it has no solution; a region without one keeps its triangles.
 * Adds to \a added and \a removed the triangles it changed; returns per region 1 where
 * it was solved. */
std::vector<std::uint8_t>
recloseRegions(const TriangleTable& table,
               const MatchingIndices& indices,
               std::vector<std::uint8_t>& in_mesh,
               const std::vector<std::vector<std::uint32_t>>& regions,
               const ClosingLimits& limits,
               int growth,
               std::size_t& added,
               std::size_t& removed);

} // namespace pcl_ufm
