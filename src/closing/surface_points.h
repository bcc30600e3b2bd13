// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "delaunay/triangle_table.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace pcl_ufm {

/** A component with fewer points than 1 / kSmallComponentRatio of the largest one is a
 * small component. */
constexpr std::uint32_t kSmallComponentRatio = 100;

/** Whether link edges (pairs of the other two corners of a point's triangles) form one
 * simple cycle. \a ends is scratch. */
bool
isOneCycle(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& link,
           std::vector<std::uint32_t>& ends);

/** The nodes of \a link in order along it where its edges form one simple cycle
 * (isOneCycle), starting at the first edge's first node; empty where they do not: the
 * rim of a closed fan, in order around its point. */
std::vector<std::uint32_t>
cycleOrder(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& link);

/** Whether the mesh triangles at v form exactly one closed fan. */
bool
isClosedDisc(const TriangleTable& table,
             const std::vector<std::uint8_t>& in_mesh,
             std::uint32_t v);

/** The other two corners of each mesh triangle at v, sorted: a point of v's link once
 * per mesh edge v-w triangle (twice where v is a closed fan). */
std::vector<std::uint32_t>
sortedLinkEnds(const TriangleTable& table,
               const std::vector<std::uint8_t>& in_mesh,
               std::uint32_t v);

/** Per point of a mesh, in one pass over the points' triangles (the closing and the
 * output need both, for every point): isClosedDisc, and whether it lies on a small
 * component, one with fewer than 1% of the largest component's points (edge-connected
 * components; a point counts in the component of its first mesh triangle). */
struct SurfacePoints {
  std::vector<std::uint8_t>
      closed;                      ///< 1: the point's mesh triangles are one closed fan
  std::vector<std::uint8_t> small; ///< 1: on a small component
  std::size_t small_count = 0;
};

/** The result does not depend on \a threads (the points' fans are checked on them). */
SurfacePoints
surfacePoints(const TriangleTable& table,
              const std::vector<std::uint8_t>& in_mesh,
              unsigned int threads = 1);

/** The points that are not one closed fan (surfacePoints' closed), ascending. */
std::vector<std::uint32_t>
unclosedPoints(const TriangleTable& table, const std::vector<std::uint8_t>& in_mesh);

/** The same, from surfacePoints' result. */
std::vector<std::uint32_t>
unclosedPoints(const SurfacePoints& surface);

} // namespace pcl_ufm
