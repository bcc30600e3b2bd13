// SPDX-License-Identifier: GPL-3.0-or-later
// Closing on meshes with known holes, and tiny clouds that only closing can finish.
#include "delaunay_backend.h"
#include "hole_closing.h"
#include "orientation.h"
#include "surface_points.h"
#include "test_support.h"
#include "triangle_table.h"
#include "umbrella_matching.h"
#include "volumetric_closing.h"

#include <gtest/gtest.h>

namespace {

namespace t = pcl_ufm::test;
using pcl_ufm::samples::Shape;

/** A matched mesh of a clean ellipsoid sampling, with the tables it was built on. */
struct MatchedMesh {
  std::vector<double> xyz;
  pcl_ufm::TriangleTable table;
  std::unique_ptr<pcl_ufm::UmbrellaMatching> matching;
  std::vector<std::uint8_t> in_mesh;

  explicit MatchedMesh(std::uint32_t seed)
  {
    const std::vector<float> points = t::sampleCoordinates(Shape::ellipsoid, 2000, 0.0, seed);
    xyz.assign(points.begin(), points.end());
    pcl_ufm::DelaunayFaces faces;
    std::string error;
    EXPECT_TRUE(pcl_ufm::computeDelaunayFaces(xyz, faces, error)) << error;
    pcl_ufm::buildTriangleTable(faces, xyz, table);
    matching = std::make_unique<pcl_ufm::UmbrellaMatching>(table);
    matching->buildInitialUmbrellas(pcl_ufm::InitialCandidates::gabriel_with_fallback, 1);
    matching->iterate(100, pcl_ufm::Schedule::coloured, 1);
    in_mesh.assign(table.triangleCount(), 0);
    for (const std::uint32_t f : matching->fullyMatchedTriangles())
      in_mesh[f] = 1;
  }

  std::size_t
  removeTrianglesAt(std::uint32_t v)
  {
    std::size_t removed = 0;
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s)
      if (in_mesh[table.vertex_triangles[s]]) {
        in_mesh[table.vertex_triangles[s]] = 0;
        ++removed;
      }
    return removed;
  }

  pcl_ufm::MeshTopology
  topology() const
  {
    std::vector<pcl_ufm::Triangle> triangles;
    for (std::size_t f = 0; f < in_mesh.size(); ++f)
      if (in_mesh[f])
        triangles.push_back(
            {table.corners[3 * f], table.corners[3 * f + 1], table.corners[3 * f + 2]});
    return pcl_ufm::computeMeshTopology(triangles, table.vertex_count);
  }
};

TEST(HoleClosing, ClosedMeshIsLeftAsItIs)
{
  MatchedMesh mesh(31);
  ASSERT_EQ(mesh.matching->matchedCount(), 2000u);
  const auto before = mesh.in_mesh;
  const auto report = pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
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
  const std::uint32_t v = 1900;
  removed += mesh.removeTrianglesAt(v);
  std::uint32_t a, b;
  mesh.table.otherCorners(mesh.table.vertex_triangles[mesh.table.vertex_offsets[v]], v, a, b);
  removed += mesh.removeTrianglesAt(a);
  EXPECT_FALSE(mesh.topology().watertight);

  const auto report = pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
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

TEST(HoleClosing, TinyConvexCloudsAreClosed)
{
  // Corners of an irregular box, of a perturbed octahedron, and a tetrahedron: too few
  // neighbours for the umbrellas to agree on their own everywhere.
  const std::vector<std::vector<float>> clouds = {
      {0, 0, 0, 1.01f, -0.013f, 0.007f, 0.02f, 0.974f, 0.028f, 1.03f, 0.961f, 0.063f,
       0.04f, -0.052f, 1.112f, 1.05f, -0.065f, 1.175f, 0.06f, 0.922f, 1.252f, 1.07f,
       0.909f, 1.343f},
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
  const auto closing = pcl_ufm::closeHoles(mesh.table, mesh.matching->indices(), mesh.in_mesh);
  EXPECT_EQ(closing.unclosed_points, 0u);
  EXPECT_EQ(pcl_ufm::removeNonManifoldEdges(mesh.table, mesh.matching->indices(), mesh.in_mesh),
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
      triangles.push_back({mesh.table.corners[3 * f], mesh.table.corners[3 * f + 1],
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
  // Batches labelled one after the other, each seeing the surface the ones before chose.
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

} // namespace
