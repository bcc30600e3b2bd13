// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "matching_indices.h"
#include "triangle_table.h"

#include <cstdint>
#include <vector>

namespace pcl_ufm {

/** What the volumetric step did. */
struct VolumetricReport {
  std::size_t regions = 0;           ///< clusters of open points labelled as a volume
  std::size_t skipped_regions = 0;   ///< large ones left out: over the memory budget
  std::size_t points = 0;            ///< open points in them
  std::size_t cells = 0;             ///< Delaunay tetrahedra labelled inside or outside
  std::size_t added_triangles = 0;   ///< into the mesh at those points
  std::size_t removed_triangles = 0; ///< from the mesh at those points
  std::size_t repair_flips = 0;      ///< tetrahedra relabelled to make the interface manifold
};

/** Clusters of open points (not a closed disc, or on a small component) with at least
 * this many points go to the volumetric step; smaller ones are left to the exact
 * closing. */
constexpr std::size_t kVolumetricRegionPoints = 200;

/** Closes large open regions as the boundary of a volume (../ALGORITHM.md section 8b):
 * the Delaunay tetrahedra around the clusters of at least \a min_region_points open
 * points are labelled inside or outside by a minimum cut. Each matched triangle of a
 * large oriented component asks for the tetrahedron in front of it to be outside and
 * the one behind inside; a face between an inside and an outside tetrahedron costs its
 * squared size (less where umbrellas picked it, nothing when matched). The triangles at
 * the open points are then replaced by the faces between the two labels: a closed set
 * of Delaunay faces, which the exact closing makes manifold afterwards. Regions are
 * taken smallest first while the tetrahedra stay within a memory bound (8 per point of
 * the cloud, 2 million + 2 per point on large clouds); the rest are left as they are. Needs the
 * table's opposite vertices; does nothing without them. Deterministic.
 * \a outward gets, per triangle of the table, its outward side where known (+1: the
 * normal of its ascending corners, -1: the other, 0: unknown): from the labels at the
 * faces between them, from the matched surface's orientation elsewhere; it is left
 * empty when no region was labelled. */
VolumetricReport
closeLargeRegionsByVolume(const TriangleTable& table,
                          const std::vector<double>& xyz,
                          const MatchingIndices& indices,
                          std::vector<std::uint8_t>& in_mesh,
                          std::vector<std::int8_t>& outward,
                          std::size_t min_region_points = kVolumetricRegionPoints);

/** Removes triangles from every edge in more than two mesh triangles until it has two:
 * the cut surface may cross itself at an edge where the closing found no fix. Those not
 * fully matched go first, larger before smaller. Returns how many were removed. */
std::size_t
removeNonManifoldEdges(const TriangleTable& table,
                       const MatchingIndices& indices,
                       std::vector<std::uint8_t>& in_mesh);

} // namespace pcl_ufm
