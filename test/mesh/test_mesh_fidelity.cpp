// SPDX-License-Identifier: GPL-3.0-or-later
// Fidelity figures on meshes made here whose answers are known: spheres against truth
// spheres of other radii, a face moved off by a known distance, a grid against its own
// points, and webs (a bridge across a U-shaped sheet, a sail to a stray point) against
// lids over round openings that are no webs.
#include <pcl_ufm/mesh_fidelity.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace {

using pcl_ufm::computeMeshFidelity;
using pcl_ufm::MeshFidelity;
using pcl_ufm::MeshFidelityParameters;
using pcl_ufm::Triangle;

constexpr double kPi = 3.14159265358979323846;

struct TestMesh {
  std::vector<double> xyz;
  std::vector<Triangle> faces;

  std::uint32_t
  addVertex(double x, double y, double z)
  {
    xyz.insert(xyz.end(), {x, y, z});
    return static_cast<std::uint32_t>(xyz.size() / 3 - 1);
  }
  const double*
  vertex(std::uint32_t v) const
  {
    return &xyz[3 * std::size_t(v)];
  }
};

/** A subdivided icosahedron on the sphere of \a radius about the origin: near-uniform
 * faces, the same directions for every radius. */
TestMesh
icosphere(int subdivisions, double radius)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TestMesh mesh;
  mesh.xyz = {-1, t,  0,  1, t, 0,  -1, -t, 0,  1, -t, 0, 0,  -1, t,  0,  1, t,
              0,  -1, -t, 0, 1, -t, t,  0,  -1, t, 0,  1, -t, 0,  -1, -t, 0, 1};
  mesh.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
        return found->second;
      const double* p = mesh.vertex(a);
      const double* q = mesh.vertex(b);
      const std::uint32_t m =
          mesh.addVertex((p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2);
      midpoints.emplace(key, m);
      return m;
    };
    std::vector<Triangle> finer;
    for (const Triangle& f : mesh.faces) {
      const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]),
                          ca = midpoint(f[2], f[0]);
      finer.insert(finer.end(),
                   {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    mesh.faces = std::move(finer);
  }
  for (std::size_t v = 0; v < mesh.xyz.size(); v += 3) {
    const double length =
        std::sqrt(mesh.xyz[v] * mesh.xyz[v] + mesh.xyz[v + 1] * mesh.xyz[v + 1] +
                  mesh.xyz[v + 2] * mesh.xyz[v + 2]);
    for (int k = 0; k < 3; ++k)
      mesh.xyz[v + k] *= radius / length;
  }
  return mesh;
}

/** Vertices position(i, j) of an m x n grid (vertex i n + j), each quad split in two;
 * with \a wrap_i (\a wrap_j) the last row (column) is joined to the first. */
template <typename Position>
TestMesh
parametricGrid(
    std::uint32_t m, std::uint32_t n, bool wrap_i, bool wrap_j, Position position)
{
  TestMesh mesh;
  for (std::uint32_t i = 0; i < m; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      const std::array<double, 3> p = position(i, j);
      mesh.addVertex(p[0], p[1], p[2]);
    }
  auto id = [&](std::uint32_t i, std::uint32_t j) { return (i % m) * n + (j % n); };
  for (std::uint32_t i = 0; i < (wrap_i ? m : m - 1); ++i)
    for (std::uint32_t j = 0; j < (wrap_j ? n : n - 1); ++j) {
      mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

/** The triangles of a fan from the first vertex of the closed polygon \a rim: a lid
 * over the opening it bounds, with no vertex of its own. */
void
addLidFan(const std::vector<std::uint32_t>& rim, TestMesh& mesh)
{
  for (std::size_t k = 1; k + 1 < rim.size(); ++k)
    mesh.faces.push_back({rim[0], rim[k + 1], rim[k]});
}

double
triangleArea(const TestMesh& mesh, const Triangle& f)
{
  const double* a = mesh.vertex(f[0]);
  const double* b = mesh.vertex(f[1]);
  const double* c = mesh.vertex(f[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {
      u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

double
boundingBoxDiagonal(const std::vector<double>& xyz)
{
  double squared = 0;
  for (int k = 0; k < 3; ++k) {
    double low = xyz[k], high = xyz[k];
    for (std::size_t i = k; i < xyz.size(); i += 3) {
      low = std::min(low, xyz[i]);
      high = std::max(high, xyz[i]);
    }
    squared += (high - low) * (high - low);
  }
  return std::sqrt(squared);
}

/** Fewer samples than the default: the tests' surfaces are small. */
MeshFidelityParameters
testParameters()
{
  MeshFidelityParameters parameters;
  parameters.surface_samples = 200000;
  return parameters;
}

MeshFidelity
fidelityOf(const TestMesh& mesh,
           const std::vector<double>& points,
           const MeshFidelityParameters& parameters = testParameters())
{
  const MeshFidelity fidelity =
      computeMeshFidelity(mesh.xyz, mesh.faces, points, parameters);
  EXPECT_TRUE(fidelity.failure_message.empty()) << fidelity.failure_message;
  return fidelity;
}

MeshFidelity
fidelityAgainst(const TestMesh& mesh, const TestMesh& truth)
{
  const MeshFidelity fidelity = computeMeshFidelity(
      mesh.xyz, mesh.faces, mesh.xyz, truth.xyz, truth.faces, testParameters());
  EXPECT_TRUE(fidelity.failure_message.empty()) << fidelity.failure_message;
  EXPECT_TRUE(fidelity.has_truth);
  return fidelity;
}

void
expectNoWebs(const MeshFidelity& fidelity)
{
  EXPECT_EQ(fidelity.web_edges, 0u);
  EXPECT_EQ(fidelity.web_triangles, 0u);
  EXPECT_TRUE(fidelity.web_faces.empty());
  EXPECT_EQ(fidelity.longest_web_edge_spacings, 0.0);
}

TEST(MeshFidelity, MeshEqualToTheTruthIsAtDistanceZero)
{
  TestMesh sphere = icosphere(4, 1.0);
  const MeshFidelity fidelity = fidelityAgainst(sphere, sphere);
  EXPECT_EQ(fidelity.unmeasured_faces, 0u);
  EXPECT_NEAR(fidelity.truth_diagonal, boundingBoxDiagonal(sphere.xyz), 1e-12);
  EXPECT_GE(fidelity.mesh_samples, 200000u);
  EXPECT_LT(fidelity.mesh_samples, 200000u + sphere.faces.size());
  EXPECT_NEAR(fidelity.truth_distance_max, 0.0, 1e-12);
  EXPECT_NEAR(fidelity.truth_distance_p999, 0.0, 1e-12);
  EXPECT_NEAR(fidelity.truth_distance_mean, 0.0, 1e-12);
  EXPECT_EQ(fidelity.truth_far_area_share, 0.0);
  EXPECT_NEAR(fidelity.truth_to_mesh_distance_max, 0.0, 1e-12);
  EXPECT_NEAR(fidelity.truth_to_mesh_distance_mean, 0.0, 1e-12);
  expectNoWebs(fidelity);

  // Faces with no area, a repeated corner, a corner out of range or not finite are
  // counted and left out: the figures stay the same.
  const std::uint32_t nan_vertex = sphere.addVertex(std::nan(""), 0, 0);
  sphere.faces.push_back({0, 1, 1});
  sphere.faces.push_back({0, 1, 99999});
  sphere.faces.push_back({0, 1, nan_vertex});
  const std::uint32_t coincident =
      sphere.addVertex(sphere.vertex(0)[0], sphere.vertex(0)[1], sphere.vertex(0)[2]);
  sphere.faces.push_back({0, 11, coincident}); // two corners at one place: no area
  const MeshFidelity with_bad_faces = computeMeshFidelity(
      sphere.xyz, sphere.faces, {}, icosphere(4, 1.0).xyz, icosphere(4, 1.0).faces);
  EXPECT_EQ(with_bad_faces.unmeasured_faces, 4u);
  EXPECT_NEAR(with_bad_faces.truth_distance_max, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(with_bad_faces.median_spacing)); // no points
  EXPECT_EQ(with_bad_faces.web_edges, 0u);
}

TEST(MeshFidelity, SphereAgainstATruthSphereOfAnotherRadius)
{
  // The unit icosphere inside the same icosphere scaled by 1 + gap: from inside a
  // convex polytope the distance to its surface is the least distance to a face plane,
  // gap h with h the distance of a face plane from the centre, 1 - 1.5e-3 < h < 1; the
  // same bounds hold for the truth's points outside the mesh.
  const TestMesh mesh = icosphere(4, 1.0);
  for (const double gap : {0.05, 0.005}) {
    const TestMesh truth = icosphere(4, 1.0 + gap);
    const MeshFidelity fidelity = fidelityAgainst(mesh, truth);
    const double diagonal = boundingBoxDiagonal(truth.xyz);
    EXPECT_NEAR(fidelity.truth_diagonal, diagonal, 1e-12);
    const double expected = gap / diagonal;
    EXPECT_NEAR(fidelity.truth_distance_max, expected, 3e-3 * expected);
    EXPECT_NEAR(fidelity.truth_distance_p999, expected, 3e-3 * expected);
    EXPECT_NEAR(fidelity.truth_distance_mean, expected, 3e-3 * expected);
    EXPECT_NEAR(fidelity.truth_to_mesh_distance_max, expected, 3e-3 * expected);
    EXPECT_NEAR(fidelity.truth_to_mesh_distance_mean, expected, 3e-3 * expected);
    EXPECT_LE(fidelity.truth_distance_p999, fidelity.truth_distance_max);
    // 0.5% of the diagonal (about 3.6) is 0.018: all of the mesh is farther at a gap of
    // 0.05, none at 0.005.
    EXPECT_EQ(fidelity.truth_far_area_share, gap > 0.018 ? 1.0 : 0.0);
  }
  // The threshold is a parameter: at 2% of the diagonal (0.073) the wide gap is near.
  MeshFidelityParameters parameters = testParameters();
  parameters.truth_far_fraction = 0.02;
  const TestMesh truth = icosphere(4, 1.05);
  EXPECT_EQ(
      computeMeshFidelity(mesh.xyz, mesh.faces, {}, truth.xyz, truth.faces, parameters)
          .truth_far_area_share,
      0.0);
}

TEST(MeshFidelity, FaceMovedOffShowsInTheMaximumNotInThePercentile)
{
  // One face of the truth lifted by 0.1 along its normal: its points are 0.1 from the
  // (convex) truth, all others on it. Its area is about 1/5120 of the whole, under the
  // 0.1% that the 99.9th percentile leaves out.
  const TestMesh truth = icosphere(4, 1.0);
  TestMesh mesh = truth;
  const std::size_t moved = 1234;
  const Triangle face = mesh.faces[moved];
  const double* a = truth.vertex(face[0]);
  const double* b = truth.vertex(face[1]);
  const double* c = truth.vertex(face[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double normal[3] = {
      u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double outward =
      normal[0] * a[0] + normal[1] * a[1] + normal[2] * a[2] > 0 ? 1 : -1;
  const double lift = 0.1;
  Triangle lifted;
  for (int k = 0; k < 3; ++k) {
    const double* p = truth.vertex(face[k]);
    lifted[k] = mesh.addVertex(p[0] + lift * outward * normal[0] / length,
                               p[1] + lift * outward * normal[1] / length,
                               p[2] + lift * outward * normal[2] / length);
  }
  mesh.faces[moved] = lifted;

  double total_area = 0;
  for (const Triangle& f : mesh.faces)
    total_area += triangleArea(mesh, f);
  const double share = triangleArea(mesh, lifted) / total_area;
  ASSERT_LT(share, 1e-3);
  const MeshFidelity fidelity = fidelityAgainst(mesh, truth);
  const double diagonal = boundingBoxDiagonal(truth.xyz);
  EXPECT_NEAR(fidelity.truth_distance_max, lift / diagonal, 1e-9);
  // Where the maximum is met: on the lifted face (in its plane, within its corners'
  // reach), the place a user looks at first.
  const std::array<double, 3>& at = fidelity.truth_distance_max_at;
  const double* la = mesh.vertex(lifted[0]);
  double plane_offset = 0.0, farthest_corner = 0.0;
  for (int k = 0; k < 3; ++k)
    plane_offset += (at[k] - la[k]) * outward * normal[k] / length;
  for (int j = 0; j < 3; ++j) {
    const double* p = mesh.vertex(lifted[j]);
    farthest_corner = std::max(farthest_corner,
                               std::sqrt((at[0] - p[0]) * (at[0] - p[0]) +
                                         (at[1] - p[1]) * (at[1] - p[1]) +
                                         (at[2] - p[2]) * (at[2] - p[2])));
  }
  EXPECT_NEAR(plane_offset, 0.0, 1e-9);
  EXPECT_LE(farthest_corner,
            std::max({std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]),
                      std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]),
                      std::hypot(b[0] - c[0], b[1] - c[1], b[2] - c[2])}) +
                1e-9);
  EXPECT_NEAR(fidelity.truth_distance_p999, 0.0, 1e-12);
  EXPECT_NEAR(fidelity.truth_distance_mean, share * lift / diagonal, 1e-9);
  EXPECT_NEAR(fidelity.truth_far_area_share, share, 1e-9);
  // The truth misses nothing but the hole under the lifted face, whose points are
  // nearer to the neighbouring faces than to the lifted one.
  EXPECT_GT(fidelity.truth_to_mesh_distance_max, 0.0);
  EXPECT_LT(fidelity.truth_to_mesh_distance_max, lift / diagonal);
}

TEST(MeshFidelity, GridAgainstItsOwnPoints)
{
  // A 10 x 10 grid of unit squares with its vertices as the points: every point's
  // nearest other is 1 away; the farthest surface point from every vertex is a
  // diagonal's midpoint, sqrt(1/2) away, and the diagonals are the longest edges.
  TestMesh grid =
      parametricGrid(11, 11, false, false, [](std::uint32_t i, std::uint32_t j) {
        return std::array<double, 3>{double(i), double(j), 0.0};
      });
  const std::vector<double> points = grid.xyz;
  MeshFidelity fidelity = fidelityOf(grid, points);
  EXPECT_FALSE(fidelity.has_truth);
  EXPECT_TRUE(std::isnan(fidelity.truth_distance_max));
  EXPECT_DOUBLE_EQ(fidelity.median_spacing, 1.0);
  EXPECT_NEAR(fidelity.points_distance_max_spacings, std::sqrt(0.5), 1e-6);
  EXPECT_LE(fidelity.points_distance_p999_spacings,
            fidelity.points_distance_max_spacings);
  EXPECT_GT(fidelity.points_distance_p999_spacings, 0.6);
  EXPECT_EQ(fidelity.points_far_area_share, 0.0);
  EXPECT_NEAR(fidelity.longest_edge_spacings, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(fidelity.long_edges, 0u);
  expectNoWebs(fidelity);

  // A separate triangle of area 0.005 fifty above the grid (0.005% of the area), with
  // vertices that are no input points: all of it is far (farther than 10 spacings),
  // at 50 to sqrt(50^2 + 0.01) from the nearest point. Its short edges take the
  // spacing of their nearest points (1): not long.
  const std::uint32_t first = grid.addVertex(0, 0, 50);
  grid.addVertex(0.1, 0, 50);
  grid.addVertex(0, 0.1, 50);
  grid.faces.push_back({first, first + 1, first + 2});
  fidelity = fidelityOf(grid, points);
  EXPECT_NEAR(fidelity.points_far_area_share, 0.005 / 100.005, 1e-12);
  // Its farthest points are its corners (0.1, 0, 50) and (0, 0.1, 50).
  EXPECT_NEAR(fidelity.points_distance_max_spacings, std::sqrt(2500.01), 1e-5);
  EXPECT_LT(fidelity.points_distance_p999_spacings, 1.0);
  EXPECT_NEAR(fidelity.longest_edge_spacings, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(fidelity.long_edges, 0u);
  // A needle of almost no area (one sample) up to z = 20 over vertex 0: its tip, no
  // input point, is 20 spacings from every point, wherever the sample falls.
  TestMesh needled = grid;
  const std::uint32_t tip = needled.addVertex(0, 0, 20);
  needled.addVertex(1e-7, 0, 0);
  needled.faces.push_back({0, tip + 1, tip});
  const MeshFidelity needle = fidelityOf(needled, points);
  EXPECT_EQ(needle.mesh_samples, fidelity.mesh_samples + 1);
  EXPECT_NEAR(needle.points_distance_max_spacings, std::sqrt(2500.01), 1e-5);
  needled.faces.erase(needled.faces.end() - 2); // without it: the needle's tip
  EXPECT_NEAR(fidelityOf(needled, points).points_distance_max_spacings, 20.0, 1e-5);
  // Ten spacings is a parameter: at 60 nothing is far.
  MeshFidelityParameters parameters = testParameters();
  parameters.points_far_spacings = 60;
  EXPECT_EQ(fidelityOf(grid, points, parameters).points_far_area_share, 0.0);
}

TEST(MeshFidelity, ClosedMeshesOfDenselySampledShapesHaveNoWebs)
{
  // A torus of radii 3 and 1, 90 x 30 vertices (steps 0.14 to 0.28 around, 0.21
  // across), and a sphere: no edge is longer than 4 local spacings.
  const TestMesh torus =
      parametricGrid(90, 30, true, true, [](std::uint32_t i, std::uint32_t j) {
        const double theta = 2 * kPi * i / 90, phi = 2 * kPi * j / 30;
        return std::array<double, 3>{(3 + std::cos(phi)) * std::cos(theta),
                                     (3 + std::cos(phi)) * std::sin(theta),
                                     std::sin(phi)};
      });
  MeshFidelity fidelity = fidelityOf(torus, torus.xyz);
  EXPECT_EQ(fidelity.long_edges, 0u);
  expectNoWebs(fidelity);
  EXPECT_NEAR(fidelity.points_distance_max_spacings * fidelity.median_spacing,
              0.5 * std::hypot(2 * kPi * 4 / 90, 2 * kPi / 30),
              0.02);
  const TestMesh sphere = icosphere(4, 1.0);
  fidelity = fidelityOf(sphere, sphere.xyz);
  EXPECT_EQ(fidelity.long_edges, 0u);
  expectNoWebs(fidelity);
}

/** A sheet 1 wide bent into a U: arms 3 long at z = 0 and z = 1 joined by a half
 * cylinder of radius 0.5, 77 x 11 vertices about 0.1 apart. The arms' ends at x = 3
 * are 1 apart in space and 3 + pi / 2 + 3 along the sheet. */
TestMesh
uSheet()
{
  const double arm = 3.0, radius = 0.5;
  const double length = 2 * arm + kPi * radius;
  return parametricGrid(77, 11, false, false, [=](std::uint32_t i, std::uint32_t j) {
    const double u = length * i / 76, v = 0.1 * j;
    if (u <= arm)
      return std::array<double, 3>{arm - u, v, 0.0};
    if (u <= arm + kPi * radius) {
      const double angle = (u - arm) / radius;
      return std::array<double, 3>{
          -radius * std::sin(angle), v, radius - radius * std::cos(angle)};
    }
    return std::array<double, 3>{u - arm - kPi * radius, v, 2 * radius};
  });
}

TEST(MeshFidelity, TriangleAcrossAUShapedSheetIsAWeb)
{
  TestMesh sheet = uSheet();
  MeshFidelity fidelity = fidelityOf(sheet, sheet.xyz);
  EXPECT_EQ(fidelity.long_edges, 0u);
  expectNoWebs(fidelity);

  // One triangle from an edge at the lower arm's end (row 0) to the upper arm's end
  // (row 76): two long edges, 1 and sqrt(1.01) long, with no way round shorter than
  // about 7.6.
  const std::uint32_t lower = 5, upper = 76 * 11 + 5;
  const std::size_t web = sheet.faces.size();
  sheet.faces.push_back({lower, lower + 1, upper});
  fidelity = fidelityOf(sheet, sheet.xyz);
  EXPECT_EQ(fidelity.long_edges, 2u);
  EXPECT_EQ(fidelity.web_edges, 2u);
  EXPECT_EQ(fidelity.web_triangles, 1u);
  ASSERT_EQ(fidelity.web_faces.size(), 1u);
  EXPECT_EQ(fidelity.web_faces[0], web);
  ASSERT_EQ(fidelity.web_edge_vertices.size(), 2u);
  EXPECT_EQ(fidelity.web_edge_vertices[0],
            (std::array<std::uint32_t, 2>{lower, upper}));
  EXPECT_EQ(fidelity.web_edge_vertices[1],
            (std::array<std::uint32_t, 2>{lower + 1, upper}));
  EXPECT_NEAR(fidelity.longest_web_edge_spacings * fidelity.median_spacing,
              std::sqrt(1.01),
              1e-6);
  EXPECT_NEAR(fidelity.median_spacing, 0.1, 0.002);

  // The same when the mesh's vertices are not the points (each vertex takes its
  // nearest point's spacing).
  std::vector<double> shifted = sheet.xyz;
  for (double& c : shifted)
    c += 1e-4;
  const MeshFidelity off_points = fidelityOf(sheet, shifted);
  EXPECT_EQ(off_points.web_faces, fidelity.web_faces);
  EXPECT_EQ(off_points.web_edge_vertices, fidelity.web_edge_vertices);

  // A detour bound above the way round (7.6 < 8 x 1): the path along the sheet is
  // found, no web.
  MeshFidelityParameters parameters = testParameters();
  parameters.web_detour_factor = 8;
  expectNoWebs(fidelityOf(sheet, sheet.xyz, parameters));
  // Long edges only from 11 local spacings (1.1): none.
  parameters = testParameters();
  parameters.long_edge_factor = 11;
  fidelity = fidelityOf(sheet, sheet.xyz, parameters);
  EXPECT_EQ(fidelity.long_edges, 0u);
  expectNoWebs(fidelity);
}

TEST(MeshFidelity, LidsOverRoundOpeningsAreNoWebs)
{
  // A disc with a round hole (rings of radius 1 to 2, 64 around), the hole closed by a
  // fan from one rim vertex: chords up to 2 long, each with the rim's arc beside it, at
  // most pi/2 times as long.
  TestMesh annulus =
      parametricGrid(11, 64, false, true, [](std::uint32_t i, std::uint32_t j) {
        const double radius = 1.0 + 0.1 * i, angle = 2 * kPi * j / 64;
        return std::array<double, 3>{
            radius * std::cos(angle), radius * std::sin(angle), 0.0};
      });
  std::vector<std::uint32_t> rim;
  for (std::uint32_t j = 0; j < 64; ++j)
    rim.push_back(j);
  addLidFan(rim, annulus);
  MeshFidelity fidelity = fidelityOf(annulus, annulus.xyz);
  EXPECT_GT(fidelity.long_edges, 40u);
  EXPECT_NEAR(fidelity.longest_edge_spacings * fidelity.median_spacing, 2.0, 1e-9);
  expectNoWebs(fidelity);

  // A cylinder (radius 1, 2 high) open at both ends, its top closed the same way.
  TestMesh cylinder =
      parametricGrid(21, 64, false, true, [](std::uint32_t i, std::uint32_t j) {
        const double angle = 2 * kPi * j / 64;
        return std::array<double, 3>{std::cos(angle), std::sin(angle), 0.1 * i};
      });
  for (std::uint32_t j = 0; j < 64; ++j)
    rim[j] = 20 * 64 + j;
  addLidFan(rim, cylinder);
  fidelity = fidelityOf(cylinder, cylinder.xyz);
  EXPECT_GT(fidelity.long_edges, 40u);
  expectNoWebs(fidelity);
  // With the detour bound under pi/2 the lid's longest chords become webs.
  MeshFidelityParameters parameters = testParameters();
  parameters.web_detour_factor = 1.2;
  EXPECT_GT(fidelityOf(cylinder, cylinder.xyz, parameters).web_edges, 0u);
}

TEST(MeshFidelity, SailToAStrayPointIsAWeb)
{
  // A stray input point 0.5 off the unit sphere, joined by two triangles to the
  // corners of one face: its three edges are long (its neighbours' spacing is about
  // 0.07) and no fine edge reaches it.
  TestMesh sphere = icosphere(4, 1.0);
  const Triangle base = sphere.faces[100];
  const double* a = sphere.vertex(base[0]);
  const std::uint32_t stray = sphere.addVertex(1.5 * a[0], 1.5 * a[1], 1.5 * a[2]);
  const std::size_t first_sail = sphere.faces.size();
  sphere.faces.push_back({stray, base[0], base[1]});
  sphere.faces.push_back({stray, base[1], base[2]});
  const MeshFidelity fidelity = fidelityOf(sphere, sphere.xyz);
  EXPECT_EQ(fidelity.long_edges, 3u);
  EXPECT_EQ(fidelity.web_edges, 3u);
  EXPECT_EQ(fidelity.web_triangles, 2u);
  EXPECT_EQ(fidelity.web_faces,
            (std::vector<std::uint32_t>{std::uint32_t(first_sail),
                                        std::uint32_t(first_sail + 1)}));
  for (const auto& edge : fidelity.web_edge_vertices)
    EXPECT_EQ(edge[1], stray);
  // The longest is the sail's edge to a corner 0.5 below the stray point, or longer.
  EXPECT_GE(fidelity.longest_web_edge_spacings * fidelity.median_spacing, 0.5 - 1e-9);
  EXPECT_LT(fidelity.longest_web_edge_spacings * fidelity.median_spacing, 0.6);
}

TEST(MeshFidelity, FiguresDoNotDependOnTheThreads)
{
  TestMesh sheet = uSheet();
  sheet.faces.push_back({5, 6, 76 * 11 + 5});
  const TestMesh truth = uSheet();
  MeshFidelityParameters parameters = testParameters();
  parameters.number_of_threads = 1;
  const MeshFidelity one = computeMeshFidelity(
      sheet.xyz, sheet.faces, sheet.xyz, truth.xyz, truth.faces, parameters);
  parameters.number_of_threads = 3;
  const MeshFidelity three = computeMeshFidelity(
      sheet.xyz, sheet.faces, sheet.xyz, truth.xyz, truth.faces, parameters);
  EXPECT_GT(one.truth_distance_max, 0.0);
  EXPECT_EQ(one.truth_distance_max, three.truth_distance_max);
  EXPECT_EQ(one.truth_distance_max_at, three.truth_distance_max_at);
  EXPECT_EQ(one.truth_distance_p999, three.truth_distance_p999);
  EXPECT_EQ(one.truth_distance_mean, three.truth_distance_mean);
  EXPECT_EQ(one.truth_far_area_share, three.truth_far_area_share);
  EXPECT_EQ(one.truth_to_mesh_distance_max, three.truth_to_mesh_distance_max);
  EXPECT_EQ(one.truth_to_mesh_distance_mean, three.truth_to_mesh_distance_mean);
  EXPECT_EQ(one.points_distance_max_spacings, three.points_distance_max_spacings);
  EXPECT_EQ(one.points_distance_p999_spacings, three.points_distance_p999_spacings);
  EXPECT_EQ(one.points_far_area_share, three.points_far_area_share);
  EXPECT_EQ(one.web_faces, three.web_faces);
  EXPECT_EQ(one.web_edge_vertices, three.web_edge_vertices);
  // Another seed moves the samples, not the maximum at a vertex far off.
  parameters.seed = 2;
  const MeshFidelity reseeded = computeMeshFidelity(
      sheet.xyz, sheet.faces, sheet.xyz, truth.xyz, truth.faces, parameters);
  EXPECT_NE(reseeded.truth_distance_mean, one.truth_distance_mean);
  EXPECT_NEAR(reseeded.truth_distance_mean, one.truth_distance_mean, 1e-5);
}

TEST(MeshFidelity, NothingToMeasure)
{
  const MeshFidelity empty = computeMeshFidelity({}, {}, {});
  EXPECT_TRUE(empty.failure_message.empty());
  EXPECT_TRUE(std::isnan(empty.median_spacing));
  EXPECT_TRUE(std::isnan(empty.points_distance_max_spacings));
  EXPECT_TRUE(std::isnan(empty.truth_distance_max_at[0]));
  EXPECT_EQ(empty.web_edges, 0u);
  // Points but no face: the spacing, no distance.
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 3, 0, 0};
  const MeshFidelity no_faces = computeMeshFidelity({}, {}, points);
  EXPECT_DOUBLE_EQ(no_faces.median_spacing, 1.0); // nearest others 1, 1, 2
  EXPECT_TRUE(std::isnan(no_faces.points_distance_max_spacings));
  // A truth with no measurable face: no truth figure.
  const TestMesh sphere = icosphere(1, 1.0);
  const MeshFidelity flat_truth =
      computeMeshFidelity(sphere.xyz, sphere.faces, {}, points, {{0, 1, 2}});
  EXPECT_FALSE(flat_truth.has_truth);
  EXPECT_EQ(flat_truth.unmeasured_truth_faces, 1u);
  EXPECT_TRUE(std::isnan(flat_truth.truth_distance_max));
}

} // namespace
