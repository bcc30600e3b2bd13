// SPDX-License-Identifier: GPL-3.0-or-later
// Local spacing, web edges and their repair (web_repair.h).
#include "closing/repair/web_repair.h"
#include "closing/surface_points.h"
#include "delaunay/gabriel_test.h"
#include "helpers/hull_mesh.h"
#include "matching/matching_indices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using pcl_ufm::test::capsAt;
using pcl_ufm::test::HullMesh;

double
distance(const std::vector<double>& xyz, std::uint32_t u, std::uint32_t v)
{
  double sum = 0.0;
  for (int c = 0; c < 3; ++c)
    sum += (xyz[3 * u + c] - xyz[3 * v + c]) * (xyz[3 * u + c] - xyz[3 * v + c]);
  return std::sqrt(sum);
}

/** No umbrella wants any triangle: the closing's own triangles. */
pcl_ufm::MatchingIndices
unmatchedIndices(const pcl_ufm::TriangleTable& table)
{
  pcl_ufm::MatchingIndices indices;
  indices.computeAll(
      table, pcl_ufm::LargeArray<std::uint8_t>(table.vertex_triangles.size(), 0));
  return indices;
}

/** The longest mesh edge at p. */
double
reachAt(const HullMesh& mesh, std::uint32_t p)
{
  double reach = 0.0;
  pcl_ufm::forEachMeshTriangleAt(
      mesh.table,
      mesh.in_mesh,
      p,
      [&](std::uint32_t, std::uint32_t a, std::uint32_t b) {
        reach = std::max({reach, distance(mesh.xyz, p, a), distance(mesh.xyz, p, b)});
      });
  return reach;
}

TEST(LocalSpacing, LatticePointsHaveTheLatticeStep)
{
  // A jitter-free cubic lattice of step 0.5: an inner point's six nearest points are
  // its axis neighbours, all Delaunay neighbours, at 0.5; the next ones are at 0.71.
  std::vector<double> xyz;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        xyz.insert(xyz.end(), {0.5 * i, 0.5 * j, 0.5 * k});
  const pcl_ufm::TriangleTable table = pcl_ufm::test::delaunayTable(xyz);
  const std::vector<float> spacing = pcl_ufm::localSpacing(table, xyz, 2);
  ASSERT_EQ(spacing.size(), xyz.size() / 3);
  for (int i = 1; i < 5; ++i)
    for (int j = 1; j < 5; ++j)
      for (int k = 1; k < 5; ++k)
        EXPECT_FLOAT_EQ(spacing[36 * i + 6 * j + k], 0.5f);
  // A corner has three neighbours at 0.5, then diagonal ones (those the degenerate
  // lattice's triangulation makes Delaunay neighbours).
  EXPECT_GE(spacing[0], 0.5f);
  EXPECT_LE(spacing[0], static_cast<float>(std::sqrt(0.5)));
  EXPECT_EQ(pcl_ufm::localSpacing(table, xyz, 1), spacing);
}

TEST(WebRepair, ClosedHullHasNoWebs)
{
  HullMesh mesh(2000, {});
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  EXPECT_TRUE(
      pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).empty());
  std::vector<std::int8_t> outward;
  const auto before = mesh.in_mesh;
  const pcl_ufm::WebRepairReport report = pcl_ufm::repairWebs(
      mesh.table, mesh.xyz, unmatchedIndices(mesh.table), mesh.in_mesh, outward, true);
  EXPECT_EQ(report.web_edges, 0u);
  EXPECT_EQ(mesh.in_mesh, before);
}

TEST(WebRepair, LidOverAnUnsampledCapIsNoWeb)
{
  // The hull of a sphere sampled everywhere but within 35 degrees of its north pole:
  // the hull spans the bare cap with long triangles whose corners are joined along the
  // cap's rim. They are long edges, not webs.
  std::vector<double> xyz;
  const int count = 3000;
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    if (z > std::cos(35.0 * M_PI / 180.0))
      continue;
    const double r = std::sqrt(1.0 - z * z), angle = 2.399963229728653 * i;
    xyz.insert(xyz.end(), {r * std::cos(angle), r * std::sin(angle), z});
  }
  const pcl_ufm::TriangleTable table = pcl_ufm::test::delaunayTable(xyz);
  std::vector<std::uint8_t> in_mesh(table.triangleCount(), 0);
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    in_mesh[t] = table.opposite[2 * t + 1] == pcl_ufm::kNoOppositeVertex ? 1 : 0;
  const std::vector<float> spacing = pcl_ufm::localSpacing(table, xyz);
  std::size_t long_edges = 0;
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    if (in_mesh[t]) {
      const std::uint32_t* c = &table.corners[3 * t];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = c[k], v = c[(k + 1) % 3];
        long_edges += pcl_ufm::isLongEdge(distance(xyz, u, v), spacing[u], spacing[v]);
      }
    }
  EXPECT_GE(long_edges, 10u) << "the lid is made of long triangles";
  EXPECT_TRUE(pcl_ufm::findWebEdges(table, xyz, in_mesh, spacing, 2).empty());
}

TEST(WebRepair, CapOverAFarFaceMovesNearTheSurface)
{
  // One point just inside a sampled sphere: every hull face makes a Delaunay
  // tetrahedron with it. Put on the surface by the farthest face, it is the tip of a
  // web reaching across the sphere; the repair puts it on the surface near it, and the
  // surface stays one closed sphere through every point.
  const int on_sphere = 1500;
  HullMesh mesh(on_sphere, {0.0, 0.30, 0.93});
  const std::uint32_t p = on_sphere;
  const std::vector<pcl_ufm::test::Cap> caps = capsAt(mesh, p);
  ASSERT_GE(caps.size(), 2u);
  for (const std::uint32_t t : caps.back().faces)
    mesh.in_mesh[t] ^= 1;
  ASSERT_TRUE(mesh.topology().watertight);
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  ASSERT_GT(reachAt(mesh, p), 20.0 * spacing[p]);
  EXPECT_EQ(pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).size(),
            3u)
      << "the cap's three edges from p";

  std::vector<std::int8_t> outward(mesh.table.triangleCount(), 1);
  const std::vector<std::uint8_t> web = mesh.in_mesh;
  const pcl_ufm::WebRepairReport report =
      pcl_ufm::repairWebs(mesh.table,
                          mesh.xyz,
                          unmatchedIndices(mesh.table),
                          mesh.in_mesh,
                          outward,
                          true,
                          2);
  EXPECT_EQ(report.web_edges, 3u);
  EXPECT_EQ(report.regions, 1u);
  EXPECT_EQ(report.repaired_regions, 1u);
  EXPECT_EQ(report.web_edges_left, 0u);
  EXPECT_TRUE(report.strays.empty()) << "a point near the surface is no stray";
  EXPECT_LE(reachAt(mesh, p), pcl_ufm::kLongEdgeFactor * spacing[p]);
  const pcl_ufm::MeshTopology after = mesh.topology();
  EXPECT_TRUE(after.watertight);
  EXPECT_EQ(after.genus, 0);
  EXPECT_EQ(after.connected_components, 1u);
  EXPECT_EQ(after.used_vertices, mesh.table.vertex_count);
  for (std::size_t t = 0; t < web.size(); ++t)
    if (mesh.in_mesh[t] && !web[t]) {
      EXPECT_EQ(outward[t], 0) << "new triangles' sides are left to the orientation";
    }
  EXPECT_TRUE(
      pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).empty());
}

/** A sampled sphere and a stray point \a height above its north pole, the stray put
 * on the closed sphere by a sail of long triangles: a cap over the sphere's face below
 * it (three triangles), or with \a two_faces over that face and its neighbour across
 * the face's first edge (four triangles over their quadrilateral). */
struct SphereWithSail {
  HullMesh mesh;
  std::uint32_t stray;
  std::vector<long> below; ///< the sphere's faces the sail replaces

  explicit SphereWithSail(double height, bool two_faces = false)
  : mesh(1500, {0.0, 0.0, 1.0 + height})
  {
    stray = static_cast<std::uint32_t>(mesh.xyz.size() / 3 - 1);
    // The sphere's own faces (its hull without the stray) are Delaunay faces here too:
    // the stray outside destroys no tetrahedron inside the sphere.
    const HullMesh sphere(1500, {});
    std::fill(mesh.in_mesh.begin(), mesh.in_mesh.end(), 0);
    long highest_face = -1;
    double highest = -1.0;
    for (std::size_t t = 0; t < sphere.in_mesh.size(); ++t) {
      if (!sphere.in_mesh[t])
        continue;
      const std::uint32_t* c = &sphere.table.corners[3 * t];
      const long f = pcl_ufm::test::findTriangle(mesh.table, c[0], c[1], c[2]);
      EXPECT_GE(f, 0);
      mesh.in_mesh[f] = 1;
      const double z =
          mesh.xyz[3 * c[0] + 2] + mesh.xyz[3 * c[1] + 2] + mesh.xyz[3 * c[2] + 2];
      if (z > highest) {
        highest = z;
        highest_face = f;
      }
    }
    below.push_back(highest_face);
    const std::uint32_t* c = &mesh.table.corners[3 * highest_face];
    // The rim of the sail: the face's corners, or the quadrilateral of the two faces.
    std::vector<std::uint32_t> rim{c[0], c[1], c[2]};
    if (two_faces) {
      // The mesh face across the face's edge c[0] c[1].
      for (int j = 0; j < 3; ++j) {
        const std::uint32_t e = mesh.table.triangle_edges[3 * highest_face + j];
        const std::uint32_t* ends = &mesh.table.edge_vertices[2 * e];
        const bool across = (ends[0] == c[0] && ends[1] == c[1]) ||
                            (ends[0] == c[1] && ends[1] == c[0]);
        if (!across)
          continue;
        for (std::uint32_t i = mesh.table.edge_offsets[e];
             i < mesh.table.edge_offsets[e + 1];
             ++i) {
          const std::uint32_t t = mesh.table.edge_triangles[i];
          if (mesh.in_mesh[t] && long(t) != highest_face) {
            std::uint32_t a, b;
            mesh.table.otherCorners(t, c[0], a, b);
            below.push_back(long(t));
            rim = {c[0], a == c[1] ? b : a, c[1], c[2]};
          }
        }
      }
      EXPECT_EQ(below.size(), 2u);
    }
    for (std::size_t i = 0; i < rim.size(); ++i) {
      const long f = pcl_ufm::test::findTriangle(
          mesh.table, stray, rim[i], rim[(i + 1) % rim.size()]);
      EXPECT_GE(f, 0) << "the stray and the rim's sides make Delaunay triangles";
      if (f >= 0)
        mesh.in_mesh[f] = 1;
    }
    for (const long f : below)
      mesh.in_mesh[f] = 0;
  }
};

/** The checks of a mesh whose stray point left: closed, one sphere through every other
 * point. */
void
expectSphereWithoutStray(const SphereWithSail& sail)
{
  const HullMesh& mesh = sail.mesh;
  const pcl_ufm::MeshTopology after = mesh.topology();
  EXPECT_TRUE(after.watertight);
  EXPECT_EQ(after.genus, 0);
  EXPECT_EQ(after.connected_components, 1u);
  EXPECT_EQ(after.used_vertices, mesh.table.vertex_count - 1);
  EXPECT_EQ(after.faces, 2u * (mesh.table.vertex_count - 1) - 4u);
  EXPECT_EQ(reachAt(mesh, sail.stray), 0.0) << "the stray is on no triangle";
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  EXPECT_TRUE(
      pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).empty());
}

TEST(WebRepair, StrayPointIsLeftOutOrKept)
{
  SphereWithSail sail(0.6);
  HullMesh& mesh = sail.mesh;
  ASSERT_TRUE(mesh.topology().watertight);
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  ASSERT_TRUE(pcl_ufm::isIsolatedPoint(mesh.table, mesh.xyz, spacing, sail.stray));
  for (std::uint32_t v = 0; v < sail.stray; v += 97)
    EXPECT_FALSE(pcl_ufm::isIsolatedPoint(mesh.table, mesh.xyz, spacing, v));
  EXPECT_EQ(pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).size(),
            3u);
  const pcl_ufm::MatchingIndices indices = unmatchedIndices(mesh.table);
  std::vector<std::int8_t> outward;

  // Kept: no fill of short triangles reaches it, and the sail stays.
  const auto with_sail = mesh.in_mesh;
  const pcl_ufm::WebRepairReport kept =
      pcl_ufm::repairWebs(mesh.table, mesh.xyz, indices, mesh.in_mesh, outward, false);
  EXPECT_EQ(kept.web_edges, 3u);
  EXPECT_EQ(kept.repaired_regions, 0u);
  EXPECT_EQ(kept.web_edges_left, 3u);
  EXPECT_TRUE(kept.strays.empty());
  EXPECT_EQ(mesh.in_mesh, with_sail);

  // Left out: the sphere is closed again below it, and the stray is on no triangle.
  const pcl_ufm::WebRepairReport left =
      pcl_ufm::repairWebs(mesh.table, mesh.xyz, indices, mesh.in_mesh, outward, true);
  EXPECT_EQ(left.repaired_regions, 1u);
  EXPECT_EQ(left.web_edges_left, 0u);
  ASSERT_EQ(left.strays.size(), 1u);
  EXPECT_EQ(left.strays[0], sail.stray);
  expectSphereWithoutStray(sail);
}

/** leaveOutSailTip on the sail's stray. */
bool
leaveOutTheStray(SphereWithSail& sail,
                 const pcl_ufm::ClosingLimits& limits,
                 std::size_t& added,
                 std::size_t& removed)
{
  HullMesh& mesh = sail.mesh;
  return pcl_ufm::leaveOutSailTip(mesh.table,
                                  unmatchedIndices(mesh.table),
                                  limits,
                                  sail.stray,
                                  mesh.in_mesh,
                                  added,
                                  removed);
}

TEST(WebRepair, SailTipLeavesAndTheFaceBelowComesBack)
{
  SphereWithSail sail(0.6);
  HullMesh& mesh = sail.mesh;
  ASSERT_TRUE(mesh.topology().watertight);
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  ASSERT_EQ(pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).size(),
            3u);
  std::size_t added = 0, removed = 0;
  EXPECT_TRUE(leaveOutTheStray(sail, pcl_ufm::ClosingLimits(), added, removed));
  EXPECT_EQ(added, 1u);
  EXPECT_EQ(removed, 3u);
  EXPECT_EQ(mesh.in_mesh[sail.below[0]], 1) << "the tetrahedron's fourth face";
  expectSphereWithoutStray(sail);
}

TEST(WebRepair, SailOverTwoFacesLeavesForACapOfItsRim)
{
  SphereWithSail sail(0.6, true);
  HullMesh& mesh = sail.mesh;
  ASSERT_EQ(sail.below.size(), 2u);
  ASSERT_TRUE(mesh.topology().watertight);
  std::size_t added = 0, removed = 0;
  EXPECT_TRUE(leaveOutTheStray(sail, pcl_ufm::ClosingLimits(), added, removed));
  EXPECT_EQ(added, 2u) << "two triangles over the quadrilateral";
  EXPECT_EQ(removed, 4u);
  expectSphereWithoutStray(sail);
}

TEST(WebRepair, SailTipStaysWhereNoAllowedFillCloses)
{
  // Nothing allowed: neither the cap nor a region fill exists, and the mesh is kept.
  SphereWithSail sail(0.6, true);
  HullMesh& mesh = sail.mesh;
  const auto before = mesh.in_mesh;
  pcl_ufm::ClosingLimits limits;
  limits.allowed_triangle = [](std::uint32_t) { return false; };
  std::size_t added = 0, removed = 0;
  EXPECT_FALSE(leaveOutTheStray(sail, limits, added, removed));
  EXPECT_EQ(mesh.in_mesh, before);
  EXPECT_EQ(added, 0u);
  EXPECT_EQ(removed, 0u);
  // Allowed, it leaves; once on no triangle, it has no fan to leave.
  EXPECT_TRUE(leaveOutTheStray(sail, pcl_ufm::ClosingLimits(), added, removed));
  EXPECT_FALSE(leaveOutTheStray(sail, pcl_ufm::ClosingLimits(), added, removed));
}

TEST(WebRepair, SailToAFarPointStaysWhereNoLocalFillExists)
{
  // A point far outside the sphere is on the hull: its triangles to the sphere's
  // horizon are all long, with no detour, so they are webs; it has no edge that is not
  // long, so no local fill exists and the mesh is left as it was.
  HullMesh mesh(1500, {0.0, 0.0, 3.0});
  const std::vector<float> spacing = pcl_ufm::localSpacing(mesh.table, mesh.xyz);
  const std::size_t webs =
      pcl_ufm::findWebEdges(mesh.table, mesh.xyz, mesh.in_mesh, spacing).size();
  EXPECT_GT(webs, 3u);
  const auto before = mesh.in_mesh;
  std::vector<std::int8_t> outward;
  const pcl_ufm::WebRepairReport report = pcl_ufm::repairWebs(
      mesh.table, mesh.xyz, unmatchedIndices(mesh.table), mesh.in_mesh, outward, false);
  EXPECT_EQ(report.web_edges, webs);
  EXPECT_EQ(report.repaired_regions, 0u);
  EXPECT_EQ(report.web_edges_left, webs);
  EXPECT_EQ(mesh.in_mesh, before);
}

} // namespace
