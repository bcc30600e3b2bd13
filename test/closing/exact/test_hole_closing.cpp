// SPDX-License-Identifier: GPL-3.0-or-later
// Closing on meshes with known holes, and tiny clouds that only closing can finish.
#include "closing/exact/hole_closing.h"
#include "closing/repair/piece_absorption.h"
#include "closing/surface_points.h"
#include "closing/volume/volumetric_closing.h"
#include "delaunay/delaunay_backend.h"
#include "delaunay/gabriel_test.h"
#include "delaunay/triangle_table.h"
#include "helpers/hull_mesh.h"
#include "helpers/test_support.h"
#include "matching/umbrella_matching.h"
#include "mesh/orientation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace {

namespace t = pcl_ufm::test;
using pcl_ufm::samples::Shape;
using pcl_ufm::test::Cap;
using pcl_ufm::test::capsAt;
using pcl_ufm::test::findTriangle;
using pcl_ufm::test::HullMesh;
using pcl_ufm::test::topologyOf;

/** A matched mesh of a clean ellipsoid sampling, with the tables it was built on. */
struct MatchedMesh {
  std::vector<double> xyz;
  pcl_ufm::TriangleTable table;
  std::unique_ptr<pcl_ufm::UmbrellaMatching> matching;
  std::vector<std::uint8_t> in_mesh;

  explicit MatchedMesh(std::uint32_t seed)
  {
    const std::vector<float> points =
        t::sampleCoordinates(Shape::ellipsoid, 2000, 0.0, seed);
    xyz.assign(points.begin(), points.end());
    pcl_ufm::DelaunayFaces faces;
    std::string error;
    EXPECT_TRUE(pcl_ufm::computeDelaunayFaces(xyz, faces, error)) << error;
    pcl_ufm::buildTriangleTable(faces, xyz, table);
    matching = std::make_unique<pcl_ufm::UmbrellaMatching>(table);
    matching->buildInitialUmbrellas(pcl_ufm::InitialCandidates::gabriel_with_fallback,
                                    1);
    matching->iterate(100, pcl_ufm::Schedule::coloured, 1);
    in_mesh.assign(table.triangleCount(), 0);
    for (const std::uint32_t f : matching->fullyMatchedTriangles())
      in_mesh[f] = 1;
  }

  std::size_t
  removeTrianglesAt(std::uint32_t v)
  {
    std::size_t removed = 0;
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1];
         ++s)
      if (in_mesh[table.vertex_triangles[s]]) {
        in_mesh[table.vertex_triangles[s]] = 0;
        ++removed;
      }
    return removed;
  }

  /** A hole of two adjacent fans: those of v and of its first triangle's next corner.
   */
  std::size_t
  removeTwoAdjacentFans(std::uint32_t v)
  {
    std::uint32_t a, b;
    table.otherCorners(table.vertex_triangles[table.vertex_offsets[v]], v, a, b);
    const std::size_t removed = removeTrianglesAt(v);
    return removed + removeTrianglesAt(a);
  }

  pcl_ufm::MeshTopology
  topology() const
  {
    return topologyOf(table, in_mesh);
  }
};

TEST(HoleClosing, ClosedMeshIsLeftAsItIs)
{
  MatchedMesh mesh(31);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  const auto before = mesh.in_mesh;
  const auto report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
  EXPECT_EQ(report.regions, 0u);
  EXPECT_EQ(mesh.in_mesh, before);
}

TEST(HoleClosing, HolesAroundRemovedFansAreClosedWithDelaunayTriangles)
{
  MatchedMesh mesh(32);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  // Three separate holes, and one hole of two adjacent fans.
  std::size_t removed = 0;
  for (const std::uint32_t v : {10u, 700u, 1400u})
    removed += mesh.removeTrianglesAt(v);
  removed += mesh.removeTwoAdjacentFans(1900);
  EXPECT_FALSE(mesh.topology().watertight);

  const auto report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
  // Holes whose points are Delaunay neighbours form one region: 1 to 4 regions.
  EXPECT_GE(report.regions, 1u);
  EXPECT_LE(report.regions, 4u);
  EXPECT_EQ(report.closed_regions, report.regions);
  EXPECT_EQ(report.unclosed_points, 0u);
  EXPECT_GT(report.added_triangles, 0u);
  const auto topology = mesh.topology();
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.genus, 0);
  EXPECT_EQ(topology.unused_vertices, 0u);
  EXPECT_EQ(topology.faces, 2u * 2000u - 4u);
  for (std::uint32_t p = 0; p < 2000; ++p)
    EXPECT_TRUE(pcl_ufm::isClosedDisc(mesh.table, mesh.in_mesh, p)) << p;
}

TEST(HoleClosing, SatSolverKeepsToTheRegionBudget)
{
  // A hole of two adjacent fans, every region sent to the SAT solver (no backtracking).
  MatchedMesh mesh(34);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  mesh.removeTwoAdjacentFans(600);
  const auto holed = mesh.in_mesh;
  pcl_ufm::ClosingLimits limits;
  limits.region_triangles = 0;

  // With the default budgets the solver closes it.
  auto report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, report.regions);
  EXPECT_GE(report.regions, 1u);
  EXPECT_TRUE(mesh.topology().watertight);

  // No conflicts for a region of its own: no instance is solved, nothing changes.
  mesh.in_mesh = holed;
  limits.sat_region_work = 0;
  report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, 0u);
  EXPECT_EQ(report.unclosed_regions, report.regions);
  EXPECT_EQ(mesh.in_mesh, holed);
}

TEST(HoleClosing, SharedSatWorkIsChargedWhatTheRoundsDidAcrossClosings)
{
  // A hole of two adjacent fans, every region sent to the SAT solver.
  MatchedMesh mesh(34);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  mesh.removeTwoAdjacentFans(600);
  const auto first_holed = mesh.in_mesh;
  pcl_ufm::ClosingLimits limits;
  limits.region_triangles = 0;
  pcl_ufm::SatWork work;
  limits.shared_sat_work = &work;

  // No work left: no instance is solved, nothing changes, the budget stays at 0.
  auto report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_GE(report.regions, 1u);
  EXPECT_EQ(report.closed_regions, 0u);
  EXPECT_EQ(mesh.in_mesh, first_holed);
  EXPECT_EQ(work.left, 0u);

  // Work enough: the hole closes, and what it cost is gone from the shared budget
  // (at least one round's constant), far less than the whole.
  const std::size_t plenty = 1000000000;
  work.left = plenty;
  report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, report.regions);
  EXPECT_TRUE(mesh.topology().watertight);
  const std::size_t first_cost = plenty - work.left;
  EXPECT_GE(first_cost, 10000u);
  EXPECT_LT(first_cost, plenty / 100);

  // A second closing with the same limits draws on what the first left: the same
  // hole again costs the same (the solver is deterministic), charged to the same
  // budget, and a budget cut to less than one round stops it.
  mesh.in_mesh = first_holed;
  report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, report.regions);
  EXPECT_EQ(plenty - work.left, 2 * first_cost);
  mesh.in_mesh = first_holed;
  work.left = 9999;
  report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, 0u);
  EXPECT_EQ(mesh.in_mesh, first_holed);
  EXPECT_EQ(work.left, 9999u);
}

TEST(HoleClosing, BacktrackingHandsTheRegionToTheSatSolverAfterItsOwnBudget)
{
  // A hole of two adjacent fans: a few backtracking steps close it.
  MatchedMesh mesh(35);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  mesh.removeTwoAdjacentFans(900);
  const auto holed = mesh.in_mesh;
  pcl_ufm::ClosingLimits limits;

  // No backtracking step before the solver, and no conflict for it: nothing closes.
  limits.sat_search_nodes = 0;
  limits.sat_region_work = 0;
  auto report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_GE(report.regions, 1u);
  EXPECT_EQ(report.closed_regions, 0u);
  EXPECT_EQ(mesh.in_mesh, holed);

  // The solver with its budget closes what the backtracking gave up on at once.
  limits.sat_region_work = pcl_ufm::ClosingLimits().sat_region_work;
  report =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh, limits);
  EXPECT_EQ(report.closed_regions, report.regions);
  EXPECT_TRUE(mesh.topology().watertight);
  EXPECT_EQ(mesh.topology().genus, 0);
}

TEST(HoleClosing, CrowdedEdgesLoseTheirUnmatchedTrianglesOnAnyNumberOfThreads)
{
  // A closed matched mesh with Delaunay triangles added on its edges, no two of them on
  // one edge: each gives a mesh edge a third triangle, and goes first (unmatched).
  MatchedMesh mesh(36);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  const auto closed = mesh.in_mesh;
  const auto& table = mesh.table;
  std::vector<std::uint8_t> touched(table.edgeCount(), 0);
  std::size_t added = 0;
  for (std::uint32_t t = 0; t < table.triangleCount() && added < 200; t += 7) {
    if (mesh.in_mesh[t])
      continue;
    bool free = true, crowds = false;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t e = table.triangle_edges[3 * t + k];
      std::uint32_t on = 0;
      for (std::uint32_t i = table.edge_offsets[e]; i < table.edge_offsets[e + 1]; ++i)
        on += mesh.in_mesh[table.edge_triangles[i]];
      free = free && !touched[e];
      crowds = crowds || on == 2;
    }
    if (!free || !crowds)
      continue;
    mesh.in_mesh[t] = 1;
    for (int k = 0; k < 3; ++k)
      touched[table.triangle_edges[3 * t + k]] = 1;
    ++added;
  }
  ASSERT_GT(added, 50u);
  auto one = mesh.in_mesh, four = mesh.in_mesh;
  EXPECT_EQ(pcl_ufm::removeNonManifoldEdges(table, mesh.matching->indices(), one, 1),
            added);
  EXPECT_EQ(pcl_ufm::removeNonManifoldEdges(table, mesh.matching->indices(), four, 4),
            added);
  EXPECT_EQ(one, closed);
  EXPECT_EQ(four, closed);
}

TEST(HoleClosing, TinyConvexCloudsAreClosed)
{
  // Corners of an irregular box, of a perturbed octahedron, and a tetrahedron: too few
  // neighbours for the umbrellas to agree on their own everywhere.
  const std::vector<std::vector<float>> clouds = {
      {0,       0,      0,      1.01f,  -0.013f, 0.007f,  0.02f,  0.974f,
       0.028f,  1.03f,  0.961f, 0.063f, 0.04f,   -0.052f, 1.112f, 1.05f,
       -0.065f, 1.175f, 0.06f,  0.922f, 1.252f,  1.07f,   0.909f, 1.343f},
      {1, 0, 0, -1, 0.01f, 0, 0, 1, 0.02f, 0.03f, -1, 0, 0, 0.02f, 1, 0.01f, 0, -1},
      {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}};
  const std::size_t expected_faces[3] = {12, 8, 4};
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    pcl_ufm::ReconstructionStatistics statistics;
    const auto triangles = t::reconstruct(clouds[c], pcl_ufm::Parameters(), statistics);
    const auto topology = pcl_ufm::computeMeshTopology(triangles, clouds[c].size() / 3);
    EXPECT_TRUE(topology.watertight) << "cloud " << c;
    EXPECT_EQ(triangles.size(), expected_faces[c]) << "cloud " << c;
    EXPECT_GT(t::signedVolume(clouds[c], triangles), 0.0) << "cloud " << c;
  }
}

/** The ellipsoid with a 300-point cap removed, closed by the volumetric step in batches
 * of \a batch_points and then by the exact closing. */
void
expectCapClosedByVolume(std::size_t batch_points)
{
  SCOPED_TRACE("batches of " + std::to_string(batch_points) + " points");
  MatchedMesh mesh(33);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  // A cap of the ellipsoid: the 300 points nearest to point 0 lose their fans.
  const double* centre = &mesh.xyz[0];
  std::vector<std::pair<double, std::uint32_t>> by_distance;
  for (std::uint32_t v = 0; v < 2000; ++v) {
    const double* p = &mesh.xyz[3 * v];
    const double d[3] = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    by_distance.emplace_back(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], v);
  }
  std::sort(by_distance.begin(), by_distance.end());
  for (std::size_t i = 0; i < 300; ++i)
    mesh.removeTrianglesAt(by_distance[i].second);
  ASSERT_FALSE(mesh.topology().watertight);

  std::vector<std::int8_t> outward;
  const auto volume =
      pcl_ufm::closeLargeRegionsByVolume(mesh.table,
                                         mesh.xyz,
                                         mesh.matching->indices(),
                                         mesh.in_mesh,
                                         outward,
                                         pcl_ufm::kVolumetricRegionPoints,
                                         batch_points);
  EXPECT_EQ(volume.regions, 1u);
  // The cap (and more: the 300 points' neighbours lose triangles too) in pieces.
  if (batch_points >= volume.points)
    EXPECT_EQ(volume.batches, 1u);
  else // halved at medians until each piece fits
    EXPECT_GE(volume.batches, (volume.points + batch_points - 1) / batch_points);
  ASSERT_EQ(outward.size(), mesh.in_mesh.size());
  EXPECT_GE(volume.points, 300u);
  EXPECT_GT(volume.cells, 0u);
  EXPECT_GT(volume.added_triangles, 0u);
  // One batch: the boundary of a volume, every edge in an even number of triangles.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t f = 0; f < mesh.in_mesh.size(); ++f)
    if (mesh.in_mesh[f])
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.table.corners[3 * f + k];
        const std::uint32_t b = mesh.table.corners[3 * f + (k + 1) % 3];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
      ++j;
    if (volume.batches == 1) {
      EXPECT_EQ((j - i) % 2, 0u) << edges[i].first << " " << edges[i].second;
    }
    i = j;
  }
  const auto closing =
      pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
  EXPECT_EQ(closing.unclosed_points, 0u);
  EXPECT_EQ(pcl_ufm::removeNonManifoldEdges(
                mesh.table, mesh.matching->indices(), mesh.in_mesh),
            0u);
  const auto topology = mesh.topology();
  EXPECT_TRUE(topology.watertight);
  EXPECT_EQ(topology.genus, 0);
  EXPECT_EQ(topology.unused_vertices, 0u);
  EXPECT_EQ(topology.faces, 2u * 2000u - 4u);

  // The outward sides the step reports orient the closed mesh without a conflict, and
  // outward: positive enclosed volume.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::int8_t> hints;
  std::size_t hinted = 0;
  for (std::size_t f = 0; f < mesh.in_mesh.size(); ++f)
    if (mesh.in_mesh[f]) {
      triangles.push_back({mesh.table.corners[3 * f],
                           mesh.table.corners[3 * f + 1],
                           mesh.table.corners[3 * f + 2]});
      hints.push_back(outward[f]);
      hinted += outward[f] != 0 ? 1 : 0;
    }
  EXPECT_GT(hinted, triangles.size() / 2);
  const auto orientation = pcl_ufm::orientTriangles(triangles, mesh.xyz, hints);
  EXPECT_EQ(orientation.conflicts, 0u);
  EXPECT_EQ(orientation.components, 1u);
  double volume6 = 0.0;
  for (const auto& t : triangles) {
    const double* a = &mesh.xyz[3 * t[0]];
    const double* b = &mesh.xyz[3 * t[1]];
    const double* c = &mesh.xyz[3 * t[2]];
    volume6 += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  EXPECT_GT(volume6, 0.0);
}

TEST(VolumetricClosing, LargeHoleIsClosedAsTheBoundaryOfAVolume)
{
  expectCapClosedByVolume(pcl_ufm::kVolumetricBatchPoints);
}

TEST(VolumetricClosing, LargeHoleIsClosedInBatches)
{
  // Batches labelled one after the other, each seeing the surface the ones before
  // chose.
  expectCapClosedByVolume(64);
}

TEST(VolumetricClosing, SmallHolesAreLeftToTheExactClosing)
{
  MatchedMesh mesh(34);
  for (const std::uint32_t v : {10u, 700u, 1400u})
    mesh.removeTrianglesAt(v);
  const auto before = mesh.in_mesh;
  std::vector<std::int8_t> outward;
  const auto volume = pcl_ufm::closeLargeRegionsByVolume(
      mesh.table, mesh.xyz, mesh.matching->indices(), mesh.in_mesh, outward);
  EXPECT_EQ(volume.regions, 0u);
  EXPECT_EQ(mesh.in_mesh, before);
  EXPECT_TRUE(outward.empty());
}

TEST(PieceAbsorption, BubblePinchedOntoTheSurfaceIsTakenApart)
{
  MatchedMesh mesh(35);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  const auto before = mesh.in_mesh;
  const pcl_ufm::TriangleTable& table = mesh.table;
  // A Delaunay tetrahedron inside, with no mesh triangle on any of its edges: its four
  // faces are a closed piece of its own, meeting the surface only at its corners.
  std::array<long, 4> bubble = {-1, -1, -1, -1};
  for (std::size_t t = 0; t < table.triangleCount() && bubble[0] < 0; ++t)
    for (int side = 0; side < 2 && bubble[0] < 0; ++side) {
      const std::uint32_t d = table.opposite[2 * t + side];
      if (d == pcl_ufm::kNoOppositeVertex)
        continue;
      const std::uint32_t* c = &table.corners[3 * t];
      const std::array<long, 4> faces = {long(t),
                                         findTriangle(table, c[0], c[1], d),
                                         findTriangle(table, c[0], c[2], d),
                                         findTriangle(table, c[1], c[2], d)};
      bool apart = true;
      for (const long f : faces)
        for (int k = 0; k < 3 && apart; ++k) {
          const std::uint32_t e = table.triangle_edges[3 * f + k];
          for (std::uint32_t i = table.edge_offsets[e]; i < table.edge_offsets[e + 1];
               ++i)
            apart = apart && !mesh.in_mesh[table.edge_triangles[i]];
        }
      if (apart)
        bubble = faces;
    }
  ASSERT_GE(bubble[0], 0);
  for (const long f : bubble)
    mesh.in_mesh[f] = 1;
  ASSERT_EQ(mesh.topology().connected_components, 2u);
  std::vector<std::int8_t> outward;
  const auto report =
      pcl_ufm::absorbSmallPieces(table, mesh.xyz, mesh.in_mesh, outward);
  EXPECT_EQ(report.pieces, 1u);
  EXPECT_EQ(report.points, 0u);
  EXPECT_EQ(report.removed_triangles, 4u);
  EXPECT_EQ(report.added_triangles, 0u);
  EXPECT_EQ(mesh.in_mesh, before);
}

TEST(PieceAbsorption, PointsOnNoTriangleGoOntoTheSurface)
{
  // Points just inside the hull are on no triangle of it. Directions, put at 0.96 of
  // the radius (the hull's faces are at over 0.99).
  const int on_sphere = 400;
  const std::vector<std::array<double, 3>> inside = {{0.0, 0.0, 1.0},
                                                     {1.0, 0.0, 0.0},
                                                     {0.0, -1.0, 0.1},
                                                     {-0.5, 0.5, -0.7},
                                                     {0.3, 0.3, -0.9}};
  std::vector<double> extra;
  for (const auto& q : inside) {
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for (const double c : q)
      extra.push_back(0.96 * c / norm);
  }
  HullMesh mesh(on_sphere, extra);
  const pcl_ufm::TriangleTable& table = mesh.table;
  ASSERT_TRUE(mesh.topology().watertight);
  ASSERT_EQ(mesh.topology().used_vertices, std::size_t(on_sphere));

  std::vector<std::int8_t> outward(table.triangleCount(), 1);
  const auto report =
      pcl_ufm::absorbSmallPieces(table, mesh.xyz, mesh.in_mesh, outward);
  EXPECT_EQ(report.pieces, 0u);
  EXPECT_EQ(report.points, inside.size());
  const pcl_ufm::MeshTopology after = mesh.topology();
  EXPECT_TRUE(after.watertight);
  EXPECT_EQ(after.genus, 0);
  EXPECT_EQ(after.used_vertices, table.vertex_count);
  EXPECT_EQ(after.connected_components, 1u);
  for (std::uint32_t v = on_sphere; v < table.vertex_count; ++v) {
    EXPECT_TRUE(pcl_ufm::isClosedDisc(table, mesh.in_mesh, v)) << v;
    // Their sides are unknown: left to the orientation.
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1];
         ++s) {
      if (mesh.in_mesh[table.vertex_triangles[s]]) {
        EXPECT_EQ(outward[table.vertex_triangles[s]], 0);
      }
    }
  }
}

TEST(PieceAbsorption, FarPointStaysApart)
{
  // A point at the centre would need edges of over 50 spacings (more than
  // kAbsorptionEdgeRatio typical edges): it stays on no triangle, and the surface is
  // left as it was.
  HullMesh mesh(40000, {0.0, 0.01, 0.02});
  const auto before = mesh.in_mesh;
  std::vector<std::int8_t> outward;
  const auto report =
      pcl_ufm::absorbSmallPieces(mesh.table, mesh.xyz, mesh.in_mesh, outward);
  EXPECT_EQ(report.points, 0u);
  EXPECT_EQ(mesh.in_mesh, before);
}

TEST(PieceAbsorption, SpikeMovesToTheNearestFace)
{
  // A point just under a hull edge, off its midpoint: a cap over either face of that
  // edge (or a face beyond) puts it on the surface. Put on the farthest, it is a spike;
  // recapSpikes moves it onto the nearest and the surface stays a sphere.
  const int on_sphere = 400;
  HullMesh hull(on_sphere, {});
  const pcl_ufm::TriangleTable& hull_table = hull.table;
  std::uint32_t t0 = 0;
  while (!hull.in_mesh[t0])
    ++t0;
  const std::uint32_t a = hull_table.corners[3 * t0],
                      b = hull_table.corners[3 * t0 + 1];
  std::array<double, 3> q;
  for (int c = 0; c < 3; ++c)
    q[c] = 0.6 * hull.xyz[3 * a + c] + 0.4 * hull.xyz[3 * b + c];
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  HullMesh mesh(on_sphere,
                {0.985 * q[0] / norm, 0.985 * q[1] / norm, 0.985 * q[2] / norm});
  const pcl_ufm::TriangleTable& table = mesh.table;
  const std::uint32_t p = on_sphere;
  const std::vector<Cap> caps = capsAt(mesh, p);
  ASSERT_GE(caps.size(), 2u);
  ASSERT_LT(caps.front().reach, caps.back().reach);
  const auto put = [&mesh](const Cap& cap) {
    for (const std::uint32_t t : cap.faces)
      mesh.in_mesh[t] ^= 1;
  };
  put(caps.front());
  const std::vector<std::uint8_t> nearest = mesh.in_mesh;
  put(caps.front());
  put(caps.back());
  ASSERT_TRUE(mesh.topology().watertight);

  // Triangles of the closing (no umbrella wants them) move; matched ones stay.
  pcl_ufm::MatchingIndices unmatched;
  unmatched.computeAll(
      table, pcl_ufm::LargeArray<std::uint8_t>(table.vertex_triangles.size(), 0));
  pcl_ufm::LargeArray<std::uint8_t> in_umbrella(table.vertex_triangles.size(), 0);
  for (std::uint32_t s = 0; s < table.vertex_triangles.size(); ++s)
    in_umbrella[s] = mesh.in_mesh[table.vertex_triangles[s]];
  pcl_ufm::MatchingIndices matched;
  matched.computeAll(table, in_umbrella);
  std::vector<std::int8_t> outward(table.triangleCount(), 1);
  const std::vector<std::uint8_t> spike = mesh.in_mesh;
  EXPECT_EQ(pcl_ufm::recapSpikes(table, mesh.xyz, matched, mesh.in_mesh, outward), 0u);
  EXPECT_EQ(mesh.in_mesh, spike);

  EXPECT_EQ(pcl_ufm::recapSpikes(table, mesh.xyz, unmatched, mesh.in_mesh, outward),
            1u);
  EXPECT_EQ(mesh.in_mesh, nearest);
  const pcl_ufm::MeshTopology after = mesh.topology();
  EXPECT_TRUE(after.watertight);
  EXPECT_EQ(after.genus, 0);
  EXPECT_EQ(after.used_vertices, table.vertex_count);
  for (const std::uint32_t t : caps.front().faces)
    if (mesh.in_mesh[t]) {
      EXPECT_EQ(outward[t], 0) << "the moved cap's sides are left to the orientation";
    }
  // Already on the nearest face: nothing moves.
  EXPECT_EQ(pcl_ufm::recapSpikes(table, mesh.xyz, unmatched, mesh.in_mesh, outward),
            0u);
  EXPECT_EQ(mesh.in_mesh, nearest);
}

} // namespace
