// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_mesh_quality POINTS MESH [options]: the quality figures of any mesh (ours or a
// peer's) against the points it was built from.
#include "support/mesh_io.h"
#include "support/point_cloud_io.h"

#include <pcl_ufm/mesh_quality.h>

#include <pcl/console/parse.h>
#include <pcl/console/time.h>
#include <pcl/conversions.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s POINTS MESH [options]\n"
      "Quality figures of a triangle mesh against the points it was built from.\n"
      "Nothing is repaired before it is measured: non-manifold meshes are counted "
      "too.\n"
      "  POINTS  .pcd, .ply (ascii/binary, float/double), .xyz/.txt (x y z [nx ny "
      "nz])\n"
      "  MESH    .ply, .obj, .off, .vtk or .stl (polygons fan-triangulated)\n"
      "Options:\n"
      "  -crease_angle DEG    an edge is creased when its two face normals differ by\n"
      "                       more than DEG degrees, 0..180 (default 60)\n"
      "  -small_hole N        a boundary loop is small with at most N edges (default "
      "8)\n"
      "  -small_component F   a component is small with fewer faces than F times the\n"
      "                       largest component's, 0..1 (default 0.01)\n"
      "  -soup                count self-intersections with the soup method even "
      "where\n"
      "                       CGAL's Polygon_mesh_processing accepts the mesh\n"
      "  -h                   this help\n"
      "Definitions: a self-intersecting face pair shares a point beyond the vertices\n"
      "and the edge the two faces share; an input point is unused when no face vertex\n"
      "lies within 1e-6 of the points' bounding-box diagonal; the distance runs from\n"
      "each input point to the nearest face.\n"
      "Prints one 'key: value' per line on stdout. Exit status 0 on success, 1 on bad\n"
      "arguments or unreadable files.\n",
      program);
}

void
printDistance(const char* key, double value)
{
  if (std::isnan(value))
    std::printf("%s: undefined (no measurable face)\n", key);
  else
    std::printf("%s: %.9g\n", key, value);
}

void
printReport(const pcl_ufm::MeshQuality& q,
            std::size_t vertices,
            const pcl_ufm::MeshQualityParameters& parameters,
            double seconds)
{
  std::printf("points: %zu\n", q.input_points);
  std::printf("vertices: %zu\n", vertices);
  std::printf("faces: %zu\n", q.faces);
  std::printf("edges: %zu\n", q.edges);
  std::printf("degenerate faces: %zu\n", q.degenerate_faces);
  std::printf("duplicate faces: %zu\n", q.duplicate_faces);
  std::printf("collinear faces: %zu\n", q.collinear_faces);
  std::printf("unmeasurable faces: %zu\n", q.unmeasurable_faces);
  std::printf("non-manifold edges: %zu\n", q.non_manifold_edges);
  std::printf("non-manifold vertices: %zu\n", q.non_manifold_vertices);
  std::printf("boundary edges: %zu\n", q.boundary_edges);
  std::printf("boundary loops: %zu\n", q.boundary_loops);
  std::printf("small boundary loops: %zu\n", q.small_boundary_loops);
  std::printf("small boundary loop edges: %zu\n", parameters.small_boundary_loop_edges);
  std::printf("connected components: %zu\n", q.connected_components);
  std::printf("small components: %zu\n", q.small_components);
  std::printf("small component fraction: %g\n", parameters.small_component_fraction);
  std::printf("self-intersecting face pairs: %zu\n", q.self_intersecting_face_pairs);
  std::printf("self-intersection method: %s\n",
              pcl_ufm::toString(q.self_intersection_method));
  std::printf("creased edges: %zu\n", q.creased_edges);
  std::printf("crease angle degrees: %g\n", q.crease_angle_degrees);
  std::printf("inconsistently oriented edges: %zu\n", q.inconsistently_oriented_edges);
  std::printf("unused input points: %zu\n", q.unused_input_points);
  std::printf("unused vertices: %zu\n", q.unused_vertices);
  std::printf("watertight: %s\n", q.watertight ? "yes" : "no");
  std::printf("euler characteristic: %ld\n", q.euler_characteristic);
  if (q.genus >= 0)
    std::printf("genus: %ld\n", q.genus);
  else
    std::printf("genus: undefined (not closed)\n");
  printDistance("point-to-mesh distance max", q.point_to_mesh_distance_max);
  printDistance("point-to-mesh distance mean", q.point_to_mesh_distance_mean);
  std::printf("time measure s: %.4f\n", seconds);
}

} // namespace

int
main(int argc, char** argv)
{
  if (pcl::console::find_switch(argc, argv, "-h") ||
      pcl::console::find_switch(argc, argv, "--help")) {
    printHelp(argv[0]);
    return 0;
  }
  if (argc < 3 || argv[1][0] == '-' || argv[2][0] == '-') {
    printHelp(argv[0]);
    return 1;
  }
  const std::string points_path = argv[1];
  const std::string mesh_path = argv[2];

  pcl_ufm::MeshQualityParameters parameters;
  int small_hole = static_cast<int>(parameters.small_boundary_loop_edges);
  pcl::console::parse_argument(
      argc, argv, "-crease_angle", parameters.crease_angle_degrees);
  pcl::console::parse_argument(argc, argv, "-small_hole", small_hole);
  pcl::console::parse_argument(
      argc, argv, "-small_component", parameters.small_component_fraction);
  if (pcl::console::find_switch(argc, argv, "-soup"))
    parameters.self_intersection_method = pcl_ufm::SelfIntersectionMethod::polygon_soup;
  if (!(parameters.crease_angle_degrees >= 0 &&
        parameters.crease_angle_degrees <= 180) ||
      small_hole < 0 ||
      !(parameters.small_component_fraction >= 0 &&
        parameters.small_component_fraction <= 1)) {
    std::fprintf(stderr, "error: bad option value (see -h)\n");
    return 1;
  }
  parameters.small_boundary_loop_edges = static_cast<std::size_t>(small_hole);

  pcl::PointCloud<pcl::PointNormal> cloud;
  bool has_normals = false;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(points_path, cloud, has_normals, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl::PolygonMesh mesh;
  if (!pcl_ufm::samples::loadMesh(mesh_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic();
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  std::vector<double> vertex_xyz;
  vertex_xyz.reserve(3 * vertices.size());
  for (const pcl::PointXYZ& v : vertices) {
    vertex_xyz.push_back(v.x);
    vertex_xyz.push_back(v.y);
    vertex_xyz.push_back(v.z);
  }
  std::vector<double> input_xyz;
  input_xyz.reserve(3 * cloud.size());
  for (const pcl::PointNormal& p : cloud) {
    input_xyz.push_back(p.x);
    input_xyz.push_back(p.y);
    input_xyz.push_back(p.z);
  }
  // loadMesh gives triangles; fan-triangulate anything larger all the same.
  std::vector<pcl_ufm::Triangle> faces;
  faces.reserve(mesh.polygons.size());
  for (const pcl::Vertices& polygon : mesh.polygons)
    for (std::size_t k = 2; k < polygon.vertices.size(); ++k)
      faces.push_back({static_cast<std::uint32_t>(polygon.vertices[0]),
                       static_cast<std::uint32_t>(polygon.vertices[k - 1]),
                       static_cast<std::uint32_t>(polygon.vertices[k])});

  const pcl_ufm::MeshQuality quality =
      pcl_ufm::computeMeshQuality(vertex_xyz, faces, &input_xyz, parameters);
  if (!quality.failure_message.empty())
    std::fprintf(stderr, "warning: %s\n", quality.failure_message.c_str());
  printReport(quality, vertices.size(), parameters, timer.toc() / 1000.0);
  return 0;
}
