// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "delaunay/triangle_table.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace pcl_ufm {

/** No cap: the cost of a cycle that has none. */
constexpr double kInfeasible = std::numeric_limits<double>::infinity();

/** Cycles longer than this get no cap (the search is cubic in the length). */
constexpr std::size_t kLongestCappedCycle = 48;

/** The Delaunay triangle with corners a, b and d, or kNoCell. */
std::uint32_t
findTriangle(const TriangleTable& table,
             std::uint32_t a,
             std::uint32_t b,
             std::uint32_t d);

/** Whether a triangle with \a in_mesh set has the edge a b. */
bool
isMeshEdge(const TriangleTable& table,
           const std::vector<std::uint8_t>& in_mesh,
           std::uint32_t a,
           std::uint32_t b);

/** The least costly cap of a cycle of points (a fan's rim, a hole's loop): Delaunay
 * triangles on the cycle's points only, none in the mesh, whose inner edges are no mesh
 * edges, that triangulate the polygon (by dynamic programming over its triangulations).
 * Put in the mesh, every side of the cycle gains one triangle and every point of it
 * one contiguous run of triangles. The cost is the sum of the squared sizes
 * (TriangleTable::size); the triangles are appended to \a cap. kInfeasible (nothing
 * appended) when there is no such cap or the cycle is longer than kLongestCappedCycle.
 * With \a allowed, only the triangles it accepts are candidates. */
double
bestCap(const TriangleTable& table,
        const std::vector<std::uint8_t>& in_mesh,
        const std::vector<std::uint32_t>& cycle,
        std::vector<std::uint32_t>& cap,
        const std::function<bool(std::uint32_t)>& allowed = {});

} // namespace pcl_ufm
