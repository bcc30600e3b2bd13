// SPDX-License-Identifier: GPL-3.0-or-later
// The closing on a virtual scan where it once closed a tube: the 8-view scan of the
// notched bracket (concave_part) with one point taken out leaves open points on both
// sides of the notch, joined over Delaunay edges across it. The exact closing filled
// them with a band of six triangles across the notch's opening (edges of 72 median
// spacings): genus 1 on a genus-0 part, 7.4% of the diagonal off it. A band joining two
// rims with triangles far larger than the surface about them is a tube, never a fill.
#include "closed_shapes.h"
#include "virtual_scanner.h"

#include <pcl_ufm/mesh_topology.h>
#include <pcl_ufm/reconstruct_surface.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using pcl_ufm::benchmark::ClosedShape;
using pcl_ufm::benchmark::ScanOptions;
using pcl_ufm::benchmark::TriangleMesh;
using pcl_ufm::benchmark::VirtualScan;

/** The benchmark's 8-view scan of \a shape (100k points, seed 1, the scanner's
 * defaults) as floats, without the point numbered \a left_out. */
std::vector<float>
scanWithout(ClosedShape shape, std::size_t left_out)
{
  TriangleMesh mesh;
  std::string error;
  EXPECT_TRUE(pcl_ufm::benchmark::makeClosedShape(
      shape, pcl_ufm::benchmark::kDefaultShapeResolution, mesh, error))
      << error;
  ScanOptions options;
  options.views = 8;
  options.points = 100000;
  options.seed = 1;
  VirtualScan scan;
  EXPECT_TRUE(pcl_ufm::benchmark::scanMesh(mesh, options, scan, error)) << error;
  std::vector<float> xyz;
  for (std::size_t i = 0; i < scan.positions.size(); ++i)
    if (i != left_out)
      for (int k = 0; k < 3; ++k)
        xyz.push_back(static_cast<float>(scan.positions[i][k]));
  return xyz;
}

double
edgeLength(const std::vector<float>& xyz, std::uint32_t a, std::uint32_t b)
{
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = double(xyz[3 * std::size_t(a) + k]) - xyz[3 * std::size_t(b) + k];
    sum += d * d;
  }
  return std::sqrt(sum);
}

TEST(ClosingTubes, NoTubeThroughTheNotchOfAScannedBracket)
{
  const std::vector<float> xyz = scanWithout(ClosedShape::concave_part, 70498);
  ASSERT_GT(xyz.size(), 3u * 90000u);
  pcl_ufm::PointView view;
  view.xyz = xyz.data();
  view.count = xyz.size() / 3;
  std::vector<pcl_ufm::Triangle> triangles;
  pcl_ufm::ReconstructionStatistics statistics;
  pcl_ufm::reconstructSurface(view, nullptr, {}, triangles, statistics);
  ASSERT_FALSE(statistics.failed());
  const pcl_ufm::MeshTopology topology =
      pcl_ufm::computeMeshTopology(triangles, view.count);
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.genus, 0); // the bracket's
  EXPECT_EQ(statistics.closing_bridging_triangles, 0u);
  // No edge anywhere near the notch's width (0.38; the scan's spacing is about 0.005).
  double longest = 0.0;
  for (const pcl_ufm::Triangle& t : triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, edgeLength(xyz, t[k], t[(k + 1) % 3]));
  EXPECT_LT(longest, 0.1);
}

} // namespace
