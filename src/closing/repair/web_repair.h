// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "closing/exact/hole_closing.h"
#include "closing/local_spacing.h"
#include "delaunay/triangle_table.h"
#include "matching/matching_indices.h"

#include <cstdint>
#include <vector>

namespace pcl_ufm {

/** A long mesh edge is a web edge when no path of mesh edges that are not long joins
 * its ends within this many times its length. A lid over an opening the scan never saw
 * has long edges whose ends are joined along the opening's rim within about pi / 2 of
 * the chord; a web across a gap between parts of the object that are near in space and
 * far apart along its surface (a hand and the head), or a sail to a stray point (whose
 * edges are all long), has no such detour. */
constexpr double kWebDetourFactor = 3.0;
/** Rings of mesh neighbours a web's region grows by, one at a time, while it has no
 * fill of edges that are not long. */
constexpr int kWebRepairGrowth = 2;

/** The web repair's SAT work (SatWork): kWebRepairSatBaseWork plus
 * kWebRepairSatWorkPerPoint per point of the cloud. */
constexpr std::size_t kWebRepairSatBaseWork = 20000000;
constexpr std::size_t kWebRepairSatWorkPerPoint = 4000;

/** The web edges of the mesh (kWebDetourFactor), ascending edge numbers. The same on
 * any number of threads. */
std::vector<std::uint32_t>
findWebEdges(const TriangleTable& table,
             const std::vector<double>& xyz,
             const std::vector<std::uint8_t>& in_mesh,
             const std::vector<float>& spacing,
             unsigned int threads = 1);

/** Takes the point \a v off the mesh (the tip of a sail) and closes the rim of its
 * fan anew with triangles \a limits allows (ClosingLimits::allowed_triangle where set;
 * repairWebs' rejects web edges): the least costly cap of Delaunay
 * triangles on the rim alone (bestCap; a tetrahedron's fourth face, where the sail is
 * three of its faces), or else the rim and the mesh around it solved again as an exact
 * problem (recloseRegions, up to kWebRepairGrowth rings). Either way every rim point
 * stays one closed fan and no handle is added (a disc for a disc). Returns whether it
 * did, and adds to \a added and \a removed the triangles it changed; where not (v is
 * no closed fan, or no such fill exists), the mesh is as it was. */
bool
leaveOutSailTip(const TriangleTable& table,
                const MatchingIndices& indices,
                const ClosingLimits& limits,
                std::uint32_t v,
                std::vector<std::uint8_t>& in_mesh,
                std::size_t& added,
                std::size_t& removed);

/** What repairWebs did. */
struct WebRepairReport {
  std::size_t web_edges = 0;        ///< web edges of the closed mesh, before the repair
  std::size_t regions = 0;          ///< regions around them re-closed or tried
  std::size_t repaired_regions = 0; ///< re-closed without a long edge
  std::size_t web_edges_left = 0;   ///< web edges after the repair
  std::size_t added_triangles = 0;
  std::size_t removed_triangles = 0;
  /** Stray points left out of the mesh (on no triangle now), ascending. */
  std::vector<std::uint32_t> strays;
};

/** Closes the mesh anew around its web edges: each region of the web triangles'
 * corners, their Delaunay neighbours over edges that are not long, and one ring of
 * mesh neighbours around them is solved again as an exact problem (closeHoles'
 * regions) whose triangles have no web edge: an edge that is not long, or a long one
 * whose ends the surface as it was joins within kWebDetourFactor times its length (a
 * lid's). It grows by rings of mesh neighbours up to kWebRepairGrowth times; where no
 * such fill exists the region keeps its triangles. Where \a leave_out_strays, such a
 * region's strays (isolated points, and the tips of sails: points whose every mesh
 * triangle has a web edge at them) leave the mesh and the rest of the region is solved
 * again; if that has no solution either, each sail tip still leaves where its rim
 * closes anew without a web (leaveOutSailTip), and the other strays stay. Every point
 * closed before stays closed (but for the strays left out). Triangles brought in get
 * \a outward 0 where it is not empty (the orientation takes their neighbours' side). */
WebRepairReport
repairWebs(const TriangleTable& table,
           const std::vector<double>& xyz,
           const MatchingIndices& indices,
           std::vector<std::uint8_t>& in_mesh,
           std::vector<std::int8_t>& outward,
           bool leave_out_strays,
           unsigned int threads = 1);

} // namespace pcl_ufm
