// SPDX-License-Identifier: GPL-3.0-or-later
// surfacePoints: which points are one closed fan, which lie on a small piece.
#include "closing/surface_points.h"
#include "delaunay/delaunay_backend.h"
#include "delaunay/gabriel_test.h"
#include "delaunay/triangle_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

constexpr std::uint32_t kSpherePoints = 800;
constexpr std::uint32_t kInnerPoints = 40;

/** kSpherePoints on the unit sphere, then kInnerPoints in a small ball at its centre.
 */
std::vector<double>
sphereWithCore()
{
  std::mt19937 random(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> xyz;
  for (std::uint32_t i = 0; i < kSpherePoints + kInnerPoints; ++i) {
    double p[3] = {normal(random), normal(random), normal(random)};
    const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double radius = i < kSpherePoints ? 1.0 : 0.1;
    for (const double c : p)
      xyz.push_back(radius * c / length *
                    (i < kSpherePoints ? 1.0 : 0.5 + (i % 7) / 14.0));
  }
  return xyz;
}

/** The triangle with corners \a a, \a b, \a c (any order), or the triangle count. */
std::size_t
findTriangle(const pcl_ufm::TriangleTable& table,
             std::uint32_t a,
             std::uint32_t b,
             std::uint32_t c)
{
  std::uint32_t key[3] = {a, b, c};
  std::sort(key, key + 3);
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    if (std::equal(key, key + 3, &table.corners[3 * t]))
      return t;
  return table.triangleCount();
}

TEST(SurfacePoints, HullIsClosedACorePieceIsSmallTheRestIsOpen)
{
  const std::vector<double> xyz = sphereWithCore();
  pcl_ufm::DelaunayFaces faces;
  std::string error;
  ASSERT_TRUE(pcl_ufm::computeDelaunayFaces(xyz, faces, error));
  pcl_ufm::TriangleTable table;
  pcl_ufm::buildTriangleTable(faces, xyz, table);
  const std::size_t count = table.triangleCount();

  // The mesh: the convex hull (the faces with the infinite vertex on one side: every
  // sphere point, one closed surface) and the four faces of one tetrahedron of core
  // points (a piece of 4 points: under 1% of the hull's).
  std::vector<std::uint8_t> in_mesh(count, 0);
  std::uint32_t core[4] = {0, 0, 0, 0};
  bool have_core = false;
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t* c = &table.corners[3 * t];
    if (table.opposite[2 * t + 1] == pcl_ufm::kNoOppositeVertex)
      in_mesh[t] = 1;
    const std::uint32_t d = table.opposite[2 * t];
    if (!have_core && c[0] >= kSpherePoints && d != pcl_ufm::kNoOppositeVertex &&
        d >= kSpherePoints) {
      core[0] = c[0];
      core[1] = c[1];
      core[2] = c[2];
      core[3] = d;
      have_core = true;
    }
  }
  ASSERT_TRUE(have_core);
  for (int skip = 0; skip < 4; ++skip) {
    std::uint32_t face[3];
    for (int k = 0, j = 0; k < 4; ++k)
      if (k != skip)
        face[j++] = core[k];
    const std::size_t t = findTriangle(table, face[0], face[1], face[2]);
    ASSERT_LT(t, count);
    in_mesh[t] = 1;
  }

  const pcl_ufm::SurfacePoints surface = pcl_ufm::surfacePoints(table, in_mesh);
  ASSERT_EQ(surface.closed.size(), kSpherePoints + kInnerPoints);
  EXPECT_EQ(surface.small_count, 4u);
  for (std::uint32_t v = 0; v < kSpherePoints + kInnerPoints; ++v) {
    const bool on_core = std::find(core, core + 4, v) != core + 4;
    SCOPED_TRACE(v);
    EXPECT_EQ(surface.closed[v], v < kSpherePoints || on_core ? 1 : 0);
    EXPECT_EQ(surface.small[v], on_core ? 1 : 0);
  }
  EXPECT_EQ(pcl_ufm::unclosedPoints(table, in_mesh).size(), kInnerPoints - 4);

  // A hull point with one triangle taken out is open; the rest of the hull stays one
  // piece and closed elsewhere.
  std::size_t removed = count;
  for (std::size_t t = 0; t < count && removed == count; ++t)
    if (in_mesh[t] && table.corners[3 * t + 2] < kSpherePoints)
      removed = t;
  in_mesh[removed] = 0;
  const pcl_ufm::SurfacePoints holed = pcl_ufm::surfacePoints(table, in_mesh);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(holed.closed[table.corners[3 * removed + k]], 0);
  EXPECT_EQ(holed.small_count, 4u);

  // The same answer on any number of threads.
  for (const unsigned int threads : {2u, 3u, 8u}) {
    const pcl_ufm::SurfacePoints again =
        pcl_ufm::surfacePoints(table, in_mesh, threads);
    EXPECT_EQ(again.closed, holed.closed);
    EXPECT_EQ(again.small, holed.small);
    EXPECT_EQ(again.small_count, holed.small_count);
  }
}

TEST(SurfacePoints, CycleOrderWalksOneCycleAndRefusesTheRest)
{
  using Link = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
  // A fan of five triangles, its link edges out of order and some reversed.
  const Link fan{{7, 3}, {5, 9}, {1, 7}, {9, 1}, {3, 5}};
  EXPECT_EQ(pcl_ufm::cycleOrder(fan), (std::vector<std::uint32_t>{7, 3, 5, 9, 1}));
  // Two cycles (a pinched point), an open path and a lone edge: no order.
  EXPECT_TRUE(pcl_ufm::cycleOrder(Link{{1, 2}, {2, 3}, {3, 1}, {4, 5}, {5, 6}, {6, 4}})
                  .empty());
  EXPECT_TRUE(pcl_ufm::cycleOrder(Link{{1, 2}, {2, 3}, {3, 4}}).empty());
  EXPECT_TRUE(pcl_ufm::cycleOrder(Link{{1, 2}}).empty());
  EXPECT_TRUE(pcl_ufm::cycleOrder(Link{}).empty());
}

} // namespace
