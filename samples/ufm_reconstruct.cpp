// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_reconstruct INPUT OUTPUT [options]: the reconstruction as a PCL-style tool.
#include "support/mesh_io.h"
#include "support/point_cloud_io.h"
#include "support/progress_line.h"

#include <pcl_ufm/mesh_quality.h>
#include <pcl_ufm/umbrella_facet_matching.h>

#include <pcl/common/io.h>
#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <string>

namespace {

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s INPUT OUTPUT [options]\n"
      "Interpolating watertight surface reconstruction by enhanced Umbrella Facet\n"
      "Matching. Every mesh vertex is an input point; every triangle a Delaunay face.\n"
      "  INPUT   .pcd, .ply (ascii/binary, float/double), .xyz/.txt (x y z [nx ny nz])\n"
      "  OUTPUT  .ply (binary), .obj, .vtk, .stl or .off, chosen by extension\n"
      "Options:\n"
      "  -max_iterations N   cap on matching iterations, N >= 0 (default 100)\n"
      "  -initial SET        candidates of the initial umbrella: gabriel (Gabriel\n"
      "                      triangles, all Delaunay triangles where that fails) or\n"
      "                      all (default gabriel)\n"
      "  -schedule S         coloured (neighbours never rebuilt together) or jacobi\n"
      "                      (all from one snapshot, the paper's) (default coloured)\n"
      "  -yield 0|1          1: at equal absolute index a point removes its own picks\n"
      "                      first; 0: the paper's order (default 1)\n"
      "  -close 0|1          1: close what the matching left open with Delaunay\n"
      "                      triangles, so that the mesh is watertight (default 1)\n"
      "  -geometric 0|1      1: the geometric index (agreement of a triangle with the\n"
      "                      local surface normals) as a queue level above size\n"
      "                      (default 1)\n"
      "  -paper              the paper's rules: -schedule jacobi -yield 0 -close 0\n"
      "                      -geometric 0\n"
      "  -quality 0|1        1: report self-intersections and creased edges of the\n"
      "                      mesh too (default 1)\n"
      "  -threads N          worker threads, 0 = one per core (default 0); the mesh\n"
      "                      does not depend on it\n"
      "  -memory_limit MB    fail early when the cloud needs more (default 0: what\n"
      "                      the machine has available)\n"
      "  -progress 0|1       a progress line on stderr for runs over a second\n"
      "                      (default 1 when stderr is a terminal, else 0)\n"
      "  -q                  quiet: no progress line\n"
      "  -h                  this help\n"
      "Prints a report, one 'key: value' per line, on stdout. Exit status 0 on\n"
      "success, 1 on bad arguments or files, 2 when the cloud cannot be meshed.\n",
      program);
}

/** The report: what the run did and what the mesh is. */
void
printReport(const pcl_ufm::ReconstructionStatistics& s,
            const pcl_ufm::MeshQuality& topology,
            bool with_geometry,
            std::size_t points,
            double seconds_read,
            double seconds_write)
{
  std::printf("points: %zu\n", points);
  std::printf("usable points: %zu\n", s.usable_points);
  std::printf("skipped points: %zu\n", s.skipped_points);
  std::printf("merged points: %zu\n", s.merged_points);
  std::printf("delaunay triangles: %zu\n", s.delaunay_triangles);
  std::printf("triangles: %zu\n", s.triangles);
  std::printf("matching percentage: %.4f\n", s.matching_percentage);
  std::printf("matched points: %zu\n", s.matched_points);
  std::printf("unmatched points: %zu\n", s.unmatched_points);
  std::printf("iterations: %d\n", s.iterations);
  std::printf("stop reason: %s\n", pcl_ufm::toString(s.stop_reason));
  std::printf("initial fallback points: %zu\n", s.initial_fallback_points);
  std::printf("umbrella-less points: %zu\n", s.umbrella_less_points);
  std::printf("closing regions: %zu\n", s.closing_regions);
  std::printf("closed regions: %zu\n", s.closed_regions);
  std::printf("unclosed regions: %zu\n", s.unclosed_regions);
  std::printf("closed points: %zu\n", s.closed_points);
  std::printf("closing added triangles: %zu\n", s.closing_added_triangles);
  std::printf("closing removed triangles: %zu\n", s.closing_removed_triangles);
  std::printf("unclosed points: %zu\n", s.unclosed_points);
  std::printf("orientation conflicts: %zu\n", s.orientation_conflicts);
  std::printf("seam removed triangles: %zu\n", s.seam_removed_triangles);
  std::printf("small component points: %zu\n", s.small_component_points);
  std::printf("boundary edges: %zu\n", topology.boundary_edges);
  std::printf("boundary loops: %zu\n", topology.boundary_loops);
  std::printf("non-manifold edges: %zu\n", topology.non_manifold_edges);
  std::printf("non-manifold vertices: %zu\n", topology.non_manifold_vertices);
  std::printf("connected components: %zu\n", topology.connected_components);
  if (with_geometry) {
    std::printf("small boundary loops: %zu\n", topology.small_boundary_loops);
    std::printf("small components: %zu\n", topology.small_components);
    std::printf("self-intersecting face pairs: %zu\n",
                topology.self_intersecting_face_pairs);
    std::printf("creased edges: %zu\n", topology.creased_edges);
  }
  std::printf("unused input points: %zu\n", topology.unused_vertices);
  std::printf("euler characteristic: %ld\n", topology.euler_characteristic);
  if (topology.genus >= 0)
    std::printf("genus: %ld\n", topology.genus);
  else
    std::printf("genus: undefined (not closed)\n");
  std::printf("watertight: %s\n", topology.watertight ? "yes" : "no");
  std::printf("time preparation s: %.4f\n", s.seconds.preparation);
  std::printf("time delaunay s: %.4f\n", s.seconds.delaunay);
  std::printf("time extraction s: %.4f\n", s.seconds.extraction);
  std::printf("time geometric index s: %.4f\n", s.seconds.geometric_index);
  std::printf("time initial umbrellas s: %.4f\n", s.seconds.initial_umbrellas);
  std::printf("time iterations s: %.4f\n", s.seconds.iterations);
  std::printf("time closing s: %.4f\n", s.seconds.closing);
  std::printf("time output s: %.4f\n", s.seconds.output);
  std::printf("time total s: %.4f\n", s.seconds.total);
  std::printf("time read s: %.4f\n", seconds_read);
  std::printf("time write s: %.4f\n", seconds_write);
}

template <typename PointT>
int
reconstructAndSave(const typename pcl::PointCloud<PointT>::Ptr& cloud,
                   const pcl_ufm::Parameters& parameters,
                   bool with_geometry,
                   const std::string& output_path,
                   double seconds_read,
                   bool show_progress)
{
  pcl::UmbrellaFacetMatching<PointT> ufm;
  ufm.setParameters(parameters);
  ufm.setInputCloud(cloud);
  pcl_ufm::samples::ProgressLine progress(show_progress);
  ufm.setProgressCallback(progress.callback());
  pcl::PolygonMesh mesh;
  ufm.reconstruct(mesh);
  progress.finish();
  const pcl_ufm::ReconstructionStatistics& statistics = ufm.getStatistics();
  if (statistics.failed()) {
    std::fprintf(stderr,
                 "error: cannot mesh this cloud: %s\n",
                 statistics.failure_message.c_str());
    return 2;
  }
  std::vector<pcl_ufm::Triangle> faces(mesh.polygons.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k)
      faces[i][k] = mesh.polygons[i].vertices[k];
  // The mesh's own figures: topology always; self-intersections and creases (the
  // costly part) unless -quality 0.
  pcl_ufm::MeshQuality topology;
  if (with_geometry) {
    pcl_ufm::PointView vertices;
    vertices.xyz = cloud->empty() ? nullptr : &(*cloud)[0].x;
    vertices.count = cloud->size();
    vertices.stride_bytes = sizeof(PointT);
    topology = pcl_ufm::computeMeshQuality(vertices, faces);
  }
  else {
    static_cast<pcl_ufm::MeshTopology&>(topology) =
        pcl_ufm::computeMeshTopology(faces, cloud->size());
  }

  pcl::console::TicToc write_timer;
  write_timer.tic();
  std::string error;
  if (!pcl_ufm::samples::saveMesh(output_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  printReport(statistics,
              topology,
              with_geometry,
              cloud->size(),
              seconds_read,
              write_timer.toc() / 1000.0);
  return 0;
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
  const std::string input_path = argv[1];
  const std::string output_path = argv[2];
  const std::string output_extension = pcl_ufm::samples::fileExtension(output_path);
  if (output_extension != ".ply" && output_extension != ".obj" &&
      output_extension != ".vtk" && output_extension != ".stl" &&
      output_extension != ".off") {
    std::fprintf(stderr,
                 "error: unknown output extension '%s' of %s (use .ply, .obj, .vtk, "
                 ".stl or .off)\n",
                 output_extension.c_str(),
                 output_path.c_str());
    return 1;
  }

  pcl_ufm::Parameters parameters;
  std::string initial = "gabriel", schedule = "coloured";
  int yield = 1, threads = 0, close = 1, quality = 1;
  pcl::console::parse_argument(argc, argv, "-max_iterations", parameters.maximum_iterations);
  pcl::console::parse_argument(argc, argv, "-initial", initial);
  pcl::console::parse_argument(argc, argv, "-schedule", schedule);
  pcl::console::parse_argument(argc, argv, "-yield", yield);
  pcl::console::parse_argument(argc, argv, "-threads", threads);
  pcl::console::parse_argument(argc, argv, "-close", close);
  pcl::console::parse_argument(argc, argv, "-quality", quality);
  int geometric = 1;
  pcl::console::parse_argument(argc, argv, "-geometric", geometric);
  int progress = pcl_ufm::samples::ProgressLine::stderrIsTerminal() ? 1 : 0;
  pcl::console::parse_argument(argc, argv, "-progress", progress);
  if (pcl::console::find_switch(argc, argv, "-q"))
    progress = 0;
  double memory_limit_mb = 0.0;
  pcl::console::parse_argument(argc, argv, "-memory_limit", memory_limit_mb);
  if (pcl::console::find_switch(argc, argv, "-paper")) {
    schedule = "jacobi";
    yield = 0;
    close = 0;
    geometric = 0;
  }
  if (parameters.maximum_iterations < 0 || threads < 0 || (yield != 0 && yield != 1) || (close != 0 && close != 1) || (quality != 0 && quality != 1) ||
      (geometric != 0 && geometric != 1) || (progress != 0 && progress != 1) ||
      !(memory_limit_mb >= 0.0) ||
      (initial != "gabriel" && initial != "all") ||
      (schedule != "coloured" && schedule != "jacobi")) {
    std::fprintf(stderr, "error: bad option value (see -h)\n");
    return 1;
  }
  parameters.initial_candidates = initial == "all"
                                      ? pcl_ufm::InitialCandidates::all_delaunay
                                      : pcl_ufm::InitialCandidates::gabriel_with_fallback;
  parameters.schedule =
      schedule == "jacobi" ? pcl_ufm::Schedule::jacobi : pcl_ufm::Schedule::coloured;
  parameters.yield_to_neighbours = yield == 1;
  parameters.close_holes = close == 1;
  parameters.geometric_index = geometric == 1;
  parameters.number_of_threads = static_cast<unsigned int>(threads);
  parameters.memory_limit_bytes = static_cast<std::size_t>(memory_limit_mb * 1048576.0);

  pcl::console::TicToc read_timer;
  read_timer.tic();
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
  bool has_normals = false;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(input_path, *cloud, has_normals, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  const double seconds_read = read_timer.toc() / 1000.0;

  // Keep the input's fields on the output vertices: normals only where there are some.
  if (has_normals)
    return reconstructAndSave<pcl::PointNormal>(
        cloud, parameters, quality == 1, output_path, seconds_read, progress == 1);
  pcl::PointCloud<pcl::PointXYZ>::Ptr positions(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(*cloud, *positions);
  return reconstructAndSave<pcl::PointXYZ>(
      positions, parameters, quality == 1, output_path, seconds_read, progress == 1);
}
