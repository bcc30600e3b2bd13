// SPDX-License-Identifier: GPL-3.0-or-later
// The least costly cap of a cycle of points, with and without a triangle filter.
#include "closing/repair/polygon_cap.h"
#include "helpers/hull_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

namespace {

/** Six points whose Delaunay triangulation holds the tetrahedron a b c d (0..3): its
 * four faces are all Delaunay triangles, so the cycle a-b-c-d has two caps, one per
 * diagonal. */
pcl_ufm::TriangleTable
tetrahedronBetweenTwoApexes()
{
  // clang-format off
  return pcl_ufm::test::delaunayTable({0.0, 0.0, 0.0,   1.0, 0.0, 0.3,   1.0, 1.0, 0.0,
                                       0.0, 1.0, 0.3,   0.5, 0.5, 2.0,   0.5, 0.5, -2.0});
  // clang-format on
}

TEST(PolygonCap, TheFilterLeavesTheOtherDiagonalsCap)
{
  const pcl_ufm::TriangleTable table = tetrahedronBetweenTwoApexes();
  const std::vector<std::uint8_t> in_mesh(table.triangleCount(), 0);
  const std::vector<std::uint32_t> cycle{0, 1, 2, 3};
  for (const auto& face :
       {std::array<std::uint32_t, 3>{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}})
    ASSERT_GE(pcl_ufm::test::findTriangle(table, face[0], face[1], face[2]), 0);

  std::vector<std::uint32_t> best;
  const double cost = pcl_ufm::bestCap(table, in_mesh, cycle, best);
  ASSERT_LT(cost, pcl_ufm::kInfeasible);
  ASSERT_EQ(best.size(), 2u);
  // A filter that accepts everything changes nothing.
  std::vector<std::uint32_t> same;
  EXPECT_EQ(
      pcl_ufm::bestCap(table, in_mesh, cycle, same, [](std::uint32_t) { return true; }),
      cost);
  EXPECT_EQ(same, best);

  // Without the best cap's first triangle: the cap on the other diagonal, which costs
  // more, and holds neither of the best cap's triangles.
  const std::uint32_t rejected = best[0];
  std::vector<std::uint32_t> other;
  const double other_cost =
      pcl_ufm::bestCap(table, in_mesh, cycle, other, [rejected](std::uint32_t t) {
        return t != rejected;
      });
  ASSERT_LT(other_cost, pcl_ufm::kInfeasible);
  EXPECT_GE(other_cost, cost);
  ASSERT_EQ(other.size(), 2u);
  for (const std::uint32_t t : other)
    EXPECT_EQ(std::count(best.begin(), best.end(), t), 0) << t;
}

TEST(PolygonCap, NoCapWhereTheFilterTakesEveryTriangle)
{
  const pcl_ufm::TriangleTable table = tetrahedronBetweenTwoApexes();
  const std::vector<std::uint8_t> in_mesh(table.triangleCount(), 0);
  std::vector<std::uint32_t> cap;
  EXPECT_EQ(pcl_ufm::bestCap(
                table, in_mesh, {0, 1, 2}, cap, [](std::uint32_t) { return false; }),
            pcl_ufm::kInfeasible);
  EXPECT_TRUE(cap.empty());
  // The same triangle without the filter: the face itself.
  EXPECT_LT(pcl_ufm::bestCap(table, in_mesh, {0, 1, 2}, cap), pcl_ufm::kInfeasible);
  ASSERT_EQ(cap.size(), 1u);
  EXPECT_EQ(static_cast<long>(cap[0]), pcl_ufm::test::findTriangle(table, 0, 1, 2));
}

} // namespace
