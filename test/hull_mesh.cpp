// SPDX-License-Identifier: GPL-3.0-or-later
#include "hull_mesh.h"

#include "delaunay_backend.h"
#include "gabriel_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace pcl_ufm {
namespace test {

MeshTopology
topologyOf(const TriangleTable& table, const std::vector<std::uint8_t>& in_mesh)
{
  std::vector<Triangle> triangles;
  for (std::size_t f = 0; f < in_mesh.size(); ++f)
    if (in_mesh[f])
      triangles.push_back(
          {table.corners[3 * f], table.corners[3 * f + 1], table.corners[3 * f + 2]});
  return computeMeshTopology(triangles, table.vertex_count);
}

TriangleTable
delaunayTable(const std::vector<double>& xyz)
{
  DelaunayFaces faces;
  std::string error;
  EXPECT_TRUE(computeDelaunayFaces(xyz, faces, error)) << error;
  TriangleTable table;
  buildTriangleTable(faces, xyz, table);
  return table;
}

HullMesh::HullMesh(int on_sphere, const std::vector<double>& extra)
{
  for (int i = 0; i < on_sphere; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / on_sphere;
    const double r = std::sqrt(1.0 - z * z), angle = 2.399963229728653 * i;
    xyz.insert(xyz.end(), {r * std::cos(angle), r * std::sin(angle), z});
  }
  xyz.insert(xyz.end(), extra.begin(), extra.end());
  table = delaunayTable(xyz);
  in_mesh.assign(table.triangleCount(), 0);
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    in_mesh[t] = table.opposite[2 * t + 1] == kNoOppositeVertex ? 1 : 0;
}

} // namespace test
} // namespace pcl_ufm
