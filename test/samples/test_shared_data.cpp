// SPDX-License-Identifier: GPL-3.0-or-later
// Real scans and meshes from ../shared/data, when that folder is there (skipped if not:
// the project's own tests do not depend on it).
#include "helpers/test_support.h"
#include "support/point_cloud_io.h"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace t = pcl_ufm::test;

bool
loadShared(const std::string& relative, std::vector<float>& xyz)
{
  const std::string path = std::string(PCL_UFM_SHARED_DATA_DIR) + "/" + relative;
  if (!std::ifstream(path).good())
    return false;
  pcl::PointCloud<pcl::PointNormal> cloud;
  pcl_ufm::samples::PointFields fields;
  std::string error;
  EXPECT_TRUE(pcl_ufm::samples::loadPointCloud(path, cloud, fields, error)) << error;
  EXPECT_EQ(fields.out_of_range_values, 0u) << path;
  xyz.clear();
  for (const auto& p : cloud) {
    xyz.push_back(p.x);
    xyz.push_back(p.y);
    xyz.push_back(p.z);
  }
  return !xyz.empty();
}

TEST(SharedData, RockerArmVerticesGiveAClosedGenusOneMesh)
{
  std::vector<float> xyz;
  if (!loadShared("rocker-arm/rocker-arm_vertices.xyz", xyz))
    GTEST_SKIP() << "no shared data";
  pcl_ufm::ReconstructionStatistics statistics;
  const auto triangles = t::reconstruct(xyz, pcl_ufm::Parameters(), statistics);
  ASSERT_FALSE(statistics.failed());
  const auto topology = pcl_ufm::computeMeshTopology(triangles, xyz.size() / 3);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
  EXPECT_EQ(topology.non_manifold_vertices, 0u);
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.genus, 1);
  EXPECT_EQ(topology.unused_vertices, 0u);
  EXPECT_EQ(t::countNonDelaunayTriangles(xyz, triangles), 0u);
}

/** Reconstructs \a xyz with the defaults: one closed surface through every point (the
 * shared clouds have no exact duplicates), without orientation conflicts. */
void
expectOneClosedSurfaceThroughEveryPoint(const std::vector<float>& xyz)
{
  pcl_ufm::ReconstructionStatistics statistics;
  const auto triangles = t::reconstruct(xyz, pcl_ufm::Parameters(), statistics);
  ASSERT_FALSE(statistics.failed());
  t::expectOneClosedSurfaceThroughEveryPoint(xyz, triangles, statistics);
  EXPECT_EQ(statistics.orientation_conflicts, 0u);
}

TEST(SharedData, RawBunnyScanGivesOneClosedSurfaceThroughEveryPoint)
{
  std::vector<float> xyz;
  if (!loadShared("stanford-bunny-raw/bunny_raw_merged_100k.xyz", xyz))
    GTEST_SKIP() << "no shared data";
  expectOneClosedSurfaceThroughEveryPoint(xyz);
}

// The dragon's thin features left small closed pieces beside the surface that the
// closing could not join to it (82 points on 16 pieces) until a piece's points grew
// their regions over near Delaunay triangles.
TEST(SharedData, DragonVerticesGiveOneClosedSurfaceThroughEveryPoint)
{
  std::vector<float> xyz;
  if (!loadShared("stanford-dragon-100k/dragon_vertices.xyz", xyz))
    GTEST_SKIP() << "no shared data";
  expectOneClosedSurfaceThroughEveryPoint(xyz);
}

} // namespace
