// SPDX-License-Identifier: GPL-3.0-or-later
// Orientation: consistent, outward, and orientable after cutting a Moebius strip.
#include "orientation.h"

#include <pcl_ufm/mesh_topology.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

/** A band of n quads around a circle, with a half twist (Moebius) or without. */
void
band(std::uint32_t n, bool twisted, Triangles& triangles, std::vector<double>& xyz)
{
  triangles.clear();
  xyz.clear();
  const double pi = std::acos(-1.0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double theta = 2.0 * pi * i / n;
    const double phi = twisted ? theta / 2.0 : 0.0;
    const double radial[3] = {std::cos(theta), std::sin(theta), 0.0};
    for (const double w : {0.3, -0.3}) { // top t_i = 2i, bottom b_i = 2i + 1
      xyz.push_back(radial[0] + w * std::cos(phi) * radial[0]);
      xyz.push_back(radial[1] + w * std::cos(phi) * radial[1]);
      xyz.push_back(w * std::sin(phi));
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t t = 2 * i, b = 2 * i + 1;
    std::uint32_t t_next = 2 * ((i + 1) % n), b_next = t_next + 1;
    if (twisted && i == n - 1)
      std::swap(t_next, b_next); // the half twist: top meets bottom
    triangles.push_back({t, b, b_next});
    triangles.push_back({t, b_next, t_next});
  }
}

pcl_ufm::MeshTopology
topologyOf(const Triangles& triangles, std::size_t vertices)
{
  return pcl_ufm::computeMeshTopology(
      std::vector<pcl_ufm::Triangle>(triangles.begin(), triangles.end()), vertices);
}

TEST(Orientation, ScrambledTorusBandIsMadeConsistent)
{
  Triangles triangles;
  std::vector<double> xyz;
  band(24, false, triangles, xyz);
  for (std::size_t t = 0; t < triangles.size(); t += 3)
    std::swap(triangles[t][0], triangles[t][1]);
  ASSERT_GT(topologyOf(triangles, 48).inconsistently_oriented_edges, 0u);
  const auto report = pcl_ufm::orientTrianglesCuttingSeams(triangles, xyz);
  EXPECT_EQ(report.conflicts, 0u);
  EXPECT_TRUE(report.removed.empty());
  EXPECT_EQ(report.components, 1u);
  EXPECT_EQ(triangles.size(), 48u);
  EXPECT_EQ(topologyOf(triangles, 48).inconsistently_oriented_edges, 0u);
}

TEST(Orientation, MoebiusStripIsCutToBeOrientable)
{
  Triangles triangles;
  std::vector<double> xyz;
  band(24, true, triangles, xyz);
  Triangles plain = triangles;
  const auto found = pcl_ufm::orientTriangles(plain, xyz);
  EXPECT_GT(found.conflicts, 0u); // no consistent orientation exists
  const auto report = pcl_ufm::orientTrianglesCuttingSeams(triangles, xyz);
  EXPECT_EQ(report.conflicts, 0u);
  EXPECT_FALSE(report.removed.empty());
  EXPECT_LE(report.removed.size(), 2u);
  EXPECT_EQ(triangles.size(), 48u - report.removed.size());
  const auto topology = topologyOf(triangles, 48);
  EXPECT_EQ(topology.inconsistently_oriented_edges, 0u);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
}

TEST(Orientation, ClosedSurfaceFacesOutward)
{
  // Octahedron with every face inward.
  const std::vector<double> xyz = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  Triangles triangles = {{0, 4, 2}, {2, 4, 1}, {1, 4, 3}, {3, 4, 0},
                         {0, 2, 5}, {2, 1, 5}, {1, 3, 5}, {3, 0, 5}};
  for (auto& t : triangles)
    std::swap(t[1], t[2]);
  std::swap(triangles[3][0], triangles[3][1]); // and one inconsistent
  pcl_ufm::orientTrianglesCuttingSeams(triangles, xyz);
  double volume = 0.0;
  for (const auto& t : triangles) {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  EXPECT_GT(volume, 0.0);
  EXPECT_EQ(topologyOf(triangles, 6).inconsistently_oriented_edges, 0u);
}

} // namespace
