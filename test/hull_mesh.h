// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes of Delaunay triangles for the tests of the closing's parts (private headers).
#pragma once

#include "triangle_table.h"

#include <pcl_ufm/mesh_topology.h>

#include <cstdint>
#include <vector>

namespace pcl_ufm {
namespace test {

/** The triangle table of the Delaunay triangulation of \a xyz (x y z per point). */
TriangleTable
delaunayTable(const std::vector<double>& xyz);

/** The topology of the table's triangles with \a in_mesh set. */
MeshTopology
topologyOf(const TriangleTable& table, const std::vector<std::uint8_t>& in_mesh);

/** The convex hull of points on the unit sphere (a spiral, then \a extra points) as a
 * mesh: the Delaunay faces with the infinite vertex behind them. Closed, with the extra
 * points on no triangle of it where they are inside. */
struct HullMesh {
  std::vector<double> xyz;
  TriangleTable table;
  std::vector<std::uint8_t> in_mesh;

  HullMesh(int on_sphere, const std::vector<double>& extra);

  MeshTopology
  topology() const
  {
    return topologyOf(table, in_mesh);
  }
};

} // namespace test
} // namespace pcl_ufm
