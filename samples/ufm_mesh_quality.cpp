// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_mesh_quality POINTS MESH [TRUTH] [options]: the quality figures of any mesh (ours
// or a peer's) against the points it was built from, and its fidelity figures (against
// a truth mesh too, when one is given).
#include "support/mesh_io.h"
#include "support/point_cloud_io.h"

#include <pcl_ufm/mesh_fidelity.h>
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
      "Usage: %s POINTS MESH [TRUTH] [options]\n"
      "Quality and fidelity figures of a triangle mesh against the points it was\n"
      "built from, and against a truth mesh when one is given. Nothing is repaired\n"
      "before it is measured: non-manifold meshes are counted too.\n"
      "  POINTS  .pcd, .ply (ascii/binary, float/double), .xyz/.txt (x y z [nx ny "
      "nz])\n"
      "  MESH    .ply, .obj, .off, .vtk or .stl (polygons fan-triangulated)\n"
      "  TRUTH   a mesh as MESH: the surface MESH should have been\n"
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
      "  -fidelity 0|1        the fidelity figures (default 1; 0 skips them, and\n"
      "                       takes no TRUTH)\n"
      "  -samples N           area samples per surface, at least (default 1000000)\n"
      "  -truth_far F         truth far area: farther than F truth diagonals (default\n"
      "                       0.005)\n"
      "  -points_far S        points far area: farther than S median spacings\n"
      "                       (default 10)\n"
      "  -long_edge F         long edge factor (default 4), see Webs below\n"
      "  -web_detour F        web detour factor (default 3), see Webs below\n"
      "  -h                   this help\n"
      "Definitions: a self-intersecting face pair shares a point beyond the vertices\n"
      "and the edge the two faces share; an input point is unused when no face vertex\n"
      "lies within 1e-6 of the points' bounding-box diagonal; the point-to-mesh\n"
      "distance runs from each input point to the nearest face.\n"
      "Fidelity: distances from a surface are area-weighted (seeded area samples, and\n"
      "for the max every vertex, edge midpoint and face centroid too); faces with no\n"
      "area or unusable corners are left out. 'truth distance' runs from the mesh to\n"
      "the truth, 'truth to mesh' back, both in truth bounding-box diagonals; 'far\n"
      "area share' is the share of the mesh's area farther than the threshold;\n"
      "'truth distance max at' is the mesh point where the largest is met. The\n"
      "median spacing is the median over the points of the distance to the nearest\n"
      "other point; 'points distance' runs from the mesh to the nearest input point\n"
      "and, like the longest edge, is in median spacings.\n"
      "Webs: the local spacing s(p) of a point is the median of its distances to its\n"
      "6 nearest other points; a mesh vertex takes its nearest point's. An edge\n"
      "(a, b) is long when |ab| > 4 min(s(a), s(b)) (-long_edge); a long edge is a\n"
      "web edge when no path of edges that are not long joins a to b within 3 |ab|\n"
      "(-web_detour): a lid over a round opening has its rim, at most pi/2 |ab|; a\n"
      "bridge between parts near in space but far apart on the surface, or a sail to\n"
      "a stray point, has none. A web triangle is a face with a web edge.\n"
      "Prints one 'key: value' per line on stdout. Exit status 0 on success, 1 on bad\n"
      "arguments or unreadable files.\n",
      program);
}

void
printFigure(const char* key, double value, const char* undefined_because)
{
  if (std::isnan(value))
    std::printf("%s: undefined (%s)\n", key, undefined_because);
  else
    std::printf("%s: %.9g\n", key, value);
}

void
printDistance(const char* key, double value)
{
  printFigure(key, value, "no measurable face");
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

void
printFidelityReport(const pcl_ufm::MeshFidelity& f, bool with_truth, double seconds)
{
  if (with_truth) {
    const char* no_truth =
        f.has_truth ? "no measurable face" : "no measurable truth face";
    printFigure("truth distance max", f.truth_distance_max, no_truth);
    if (!std::isnan(f.truth_distance_max_at[0]))
      std::printf("truth distance max at: %.9g %.9g %.9g\n",
                  f.truth_distance_max_at[0],
                  f.truth_distance_max_at[1],
                  f.truth_distance_max_at[2]);
    printFigure("truth distance p99.9", f.truth_distance_p999, no_truth);
    printFigure("truth distance mean", f.truth_distance_mean, no_truth);
    printFigure("truth far area share", f.truth_far_area_share, no_truth);
    printFigure("truth to mesh distance max", f.truth_to_mesh_distance_max, no_truth);
    printFigure("truth to mesh distance mean", f.truth_to_mesh_distance_mean, no_truth);
  }
  const char* no_spacing = "fewer than two distinct points";
  const char* no_face =
      std::isnan(f.median_spacing) ? no_spacing : "no measurable face";
  printFigure("median spacing", f.median_spacing, no_spacing);
  printFigure("points distance max spacings", f.points_distance_max_spacings, no_face);
  printFigure(
      "points distance p99.9 spacings", f.points_distance_p999_spacings, no_face);
  printFigure("points far area share", f.points_far_area_share, no_face);
  printFigure("longest edge spacings", f.longest_edge_spacings, no_face);
  std::printf("long edges: %zu\n", f.long_edges);
  std::printf("web triangles: %zu\n", f.web_triangles);
  std::printf("web edges: %zu\n", f.web_edges);
  std::printf("longest web edge spacings: %.9g\n", f.longest_web_edge_spacings);
  std::printf("fidelity skipped faces: %zu\n", f.unmeasured_faces);
  std::printf("time fidelity s: %.4f\n", seconds);
}

/** The mesh's vertices as doubles and its polygons fan-triangulated (loadMesh gives
 * triangles; anything larger is split all the same). */
void
toArrays(const pcl::PolygonMesh& mesh,
         std::vector<double>& vertex_xyz,
         std::vector<pcl_ufm::Triangle>& faces)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  vertex_xyz.clear();
  vertex_xyz.reserve(3 * vertices.size());
  for (const pcl::PointXYZ& v : vertices) {
    vertex_xyz.push_back(v.x);
    vertex_xyz.push_back(v.y);
    vertex_xyz.push_back(v.z);
  }
  faces.clear();
  faces.reserve(mesh.polygons.size());
  for (const pcl::Vertices& polygon : mesh.polygons)
    for (std::size_t k = 2; k < polygon.vertices.size(); ++k)
      faces.push_back({static_cast<std::uint32_t>(polygon.vertices[0]),
                       static_cast<std::uint32_t>(polygon.vertices[k - 1]),
                       static_cast<std::uint32_t>(polygon.vertices[k])});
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
  const bool with_truth = argc > 3 && argv[3][0] != '-';
  const std::string truth_path = with_truth ? argv[3] : "";

  pcl_ufm::MeshQualityParameters parameters;
  int small_hole = static_cast<int>(parameters.small_boundary_loop_edges);
  pcl::console::parse_argument(
      argc, argv, "-crease_angle", parameters.crease_angle_degrees);
  pcl::console::parse_argument(argc, argv, "-small_hole", small_hole);
  pcl::console::parse_argument(
      argc, argv, "-small_component", parameters.small_component_fraction);
  if (pcl::console::find_switch(argc, argv, "-soup"))
    parameters.self_intersection_method = pcl_ufm::SelfIntersectionMethod::polygon_soup;
  pcl_ufm::MeshFidelityParameters fidelity_parameters;
  int fidelity = 1;
  int samples = static_cast<int>(fidelity_parameters.surface_samples);
  pcl::console::parse_argument(argc, argv, "-fidelity", fidelity);
  pcl::console::parse_argument(argc, argv, "-samples", samples);
  pcl::console::parse_argument(
      argc, argv, "-truth_far", fidelity_parameters.truth_far_fraction);
  pcl::console::parse_argument(
      argc, argv, "-points_far", fidelity_parameters.points_far_spacings);
  pcl::console::parse_argument(
      argc, argv, "-long_edge", fidelity_parameters.long_edge_factor);
  pcl::console::parse_argument(
      argc, argv, "-web_detour", fidelity_parameters.web_detour_factor);
  if (!(parameters.crease_angle_degrees >= 0 &&
        parameters.crease_angle_degrees <= 180) ||
      small_hole < 0 ||
      !(parameters.small_component_fraction >= 0 &&
        parameters.small_component_fraction <= 1) ||
      (fidelity != 0 && fidelity != 1) || samples < 0 ||
      !(fidelity_parameters.truth_far_fraction >= 0) ||
      !(fidelity_parameters.points_far_spacings >= 0) ||
      !(fidelity_parameters.long_edge_factor > 0) ||
      !(fidelity_parameters.web_detour_factor > 0)) {
    std::fprintf(stderr, "error: bad option value (see -h)\n");
    return 1;
  }
  if (with_truth && fidelity == 0) {
    std::fprintf(stderr,
                 "error: a TRUTH mesh needs the fidelity figures (-fidelity 1)\n");
    return 1;
  }
  parameters.small_boundary_loop_edges = static_cast<std::size_t>(small_hole);
  fidelity_parameters.surface_samples = static_cast<std::size_t>(samples);

  pcl::PointCloud<pcl::PointNormal> cloud;
  pcl_ufm::samples::PointFields fields;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(points_path, cloud, fields, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl::PolygonMesh mesh, truth;
  std::size_t mesh_out_of_range = 0, truth_out_of_range = 0;
  if (!pcl_ufm::samples::loadMesh(mesh_path, mesh, mesh_out_of_range, error) ||
      (with_truth &&
       !pcl_ufm::samples::loadMesh(truth_path, truth, truth_out_of_range, error))) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl_ufm::samples::warnOutOfRangeValues(points_path,
                                         fields.out_of_range_values,
                                         "their points count as unused input points");
  pcl_ufm::samples::warnOutOfRangeValues(
      mesh_path, mesh_out_of_range, "the faces on their vertices are not measured");
  pcl_ufm::samples::warnOutOfRangeValues(
      truth_path, truth_out_of_range, "the faces on their vertices are not measured");

  pcl::console::TicToc timer;
  timer.tic();
  std::vector<double> vertex_xyz;
  std::vector<pcl_ufm::Triangle> faces;
  toArrays(mesh, vertex_xyz, faces);
  std::vector<double> input_xyz;
  input_xyz.reserve(3 * cloud.size());
  for (const pcl::PointNormal& p : cloud) {
    input_xyz.push_back(p.x);
    input_xyz.push_back(p.y);
    input_xyz.push_back(p.z);
  }

  const pcl_ufm::MeshQuality quality =
      pcl_ufm::computeMeshQuality(vertex_xyz, faces, &input_xyz, parameters);
  if (!quality.failure_message.empty())
    std::fprintf(stderr, "warning: %s\n", quality.failure_message.c_str());
  printReport(quality, vertex_xyz.size() / 3, parameters, timer.toc() / 1000.0);
  if (fidelity == 0)
    return 0;

  // Its own clock: the quality's "time measure s" keeps its meaning.
  timer.tic();
  std::vector<double> truth_xyz;
  std::vector<pcl_ufm::Triangle> truth_faces;
  if (with_truth)
    toArrays(truth, truth_xyz, truth_faces);
  const pcl_ufm::MeshFidelity figures =
      with_truth ? pcl_ufm::computeMeshFidelity(vertex_xyz,
                                                faces,
                                                input_xyz,
                                                truth_xyz,
                                                truth_faces,
                                                fidelity_parameters)
                 : pcl_ufm::computeMeshFidelity(
                       vertex_xyz, faces, input_xyz, fidelity_parameters);
  if (!figures.failure_message.empty())
    std::fprintf(stderr, "warning: %s\n", figures.failure_message.c_str());
  printFidelityReport(figures, with_truth, timer.toc() / 1000.0);
  return 0;
}
