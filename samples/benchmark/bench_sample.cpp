// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_bench_sample: makes the clouds of the scale sweep and the truth-known clouds of
// the fidelity measurements.
//   ufm_bench_sample subsample INPUT N OUTPUT.xyz [-seed S]
//     N points of INPUT drawn uniformly at random without replacement (normals kept).
//   ufm_bench_sample surface MESH N OUTPUT.xyz [-noise F | -noise_diagonal G] [-seed S]
//     N points sampled area-uniformly on MESH's triangles, each moved by isotropic
//     Gaussian noise of standard deviation F times the expected sample spacing
//     sqrt(area / N), or G times the diagonal of the mesh's bounding box; written with
//     the normal of its triangle.
//   ufm_bench_sample scan MESH OUTPUT.xyz [-views K] [-points N] [-grazing DEG]
//                    [-range_noise F] [-misalign F] [-strays N] [-seed S]
//     A virtual range scan of MESH (virtual_scanner.h): K pinhole views around it,
//     first hits only, grazing hits dropped, range noise, a registration error per
//     view, stray points last; normals toward the scanner.
//   ufm_bench_sample shape NAME OUTPUT.off [-resolution R]
//     A generated closed mesh of known genus (closed_shapes.h), verified watertight,
//     free of self-intersections and of its genus before it is written.
#include "closed_shapes.h"
#include "support/point_cloud_io.h"
#include "triangle_mesh.h"
#include "virtual_scanner.h"

#include <pcl_ufm/mesh_quality.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using pcl_ufm::benchmark::TriangleMesh;

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s subsample INPUT N OUTPUT.xyz [-seed S]\n"
      "       %s surface MESH N OUTPUT.xyz [-noise F | -noise_diagonal G]\n"
      "                  [-seed S]\n"
      "       %s scan MESH OUTPUT.xyz [-views K] [-points N] [-grazing DEG]\n"
      "                  [-range_noise F] [-misalign F] [-strays N] [-seed S]\n"
      "       %s shape NAME OUTPUT.off [-resolution R]\n"
      "subsample: N points of INPUT uniformly at random without replacement.\n"
      "surface:   N points area-uniformly on MESH's triangles, plus isotropic\n"
      "           Gaussian noise of F x sqrt(area / N) (default F 0.1), or of G x\n"
      "           the bounding-box diagonal, with the triangle's normal.\n"
      "scan:      a virtual range scan of MESH: K views (default 8) on a Fibonacci\n"
      "           sphere at 2 bounding-box diagonals from the centre, each a pinhole\n"
      "           raster of the same pixel pitch, sized so that about N points\n"
      "           (default 100000) are kept in all; first hits only, hits whose ray\n"
      "           meets the normal at more than DEG degrees dropped (default 75);\n"
      "           Gaussian range noise along the ray of F x the diagonal (default\n"
      "           1e-4); each view moved by its own rigid error of about F x the\n"
      "           diagonal (-misalign, default 2e-4); N strays (default 0): mixed\n"
      "           pixels at depth jumps and points lifted off the surface, at least\n"
      "           2 pixel spacings from it, written last. x y z nx ny nz, normals\n"
      "           toward the scanner, the views' points one view after the other.\n"
      "shape:     a closed triangle mesh of known genus, NAME one of sphere (0),\n"
      "           torus (1), double-torus (2), pretzel (3), thin-legs (0),\n"
      "           box-with-hole (1), concave-part (0); about R edges across its\n"
      "           largest extent (default 100, at least 10); checked watertight,\n"
      "           free of self-intersections and of its genus before it is written.\n"
      "Seed default 1. Exit status 0 on success, 1 on bad arguments or files.\n",
      program,
      program,
      program,
      program);
}

bool
parseCount(const char* text, std::size_t& count, bool zero_allowed = false)
{
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || (value == 0 && !zero_allowed) || text[0] == '-')
    return false;
  count = static_cast<std::size_t>(value);
  return true;
}

/** A finite real of at least 0. */
bool
parseReal(const char* text, double& real)
{
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < 0.0)
    return false;
  real = value;
  return true;
}

int
subsample(const std::string& input_path,
          std::size_t count,
          const std::string& output_path,
          std::uint64_t seed)
{
  Cloud cloud;
  pcl_ufm::samples::PointFields fields;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(input_path, cloud, fields, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl_ufm::samples::warnOutOfRangeValues(
      input_path, fields.out_of_range_values, "the subset keeps them as NaN");
  const bool has_normals = fields.normals;
  if (count > cloud.size()) {
    std::fprintf(
        stderr, "error: %zu points asked of a cloud of %zu\n", count, cloud.size());
    return 1;
  }
  // Partial Fisher-Yates shuffle: the first count entries are a uniform random subset.
  std::vector<std::size_t> order(cloud.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 generator(seed);
  for (std::size_t i = 0; i < count; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, order.size() - 1);
    std::swap(order[i], order[pick(generator)]);
  }
  std::sort(order.begin(), order.begin() + count); // keep the file's order
  Cloud subset;
  subset.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    subset.push_back(cloud[order[i]]);
  if (!pcl_ufm::samples::savePointCloudXYZ(output_path, subset, has_normals, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  std::printf("points: %zu\nof: %zu\nseed: %llu\n",
              count,
              cloud.size(),
              static_cast<unsigned long long>(seed));
  return 0;
}

Eigen::Vector3d
vertexOf(const TriangleMesh& mesh, std::size_t index)
{
  return {mesh.vertex_xyz[3 * index],
          mesh.vertex_xyz[3 * index + 1],
          mesh.vertex_xyz[3 * index + 2]};
}

int
sampleSurface(const std::string& mesh_path,
              std::size_t count,
              const std::string& output_path,
              double noise_fraction,
              bool noise_of_diagonal,
              std::uint64_t seed)
{
  TriangleMesh mesh;
  std::string error;
  if (!pcl_ufm::benchmark::loadTriangleMesh(mesh_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }

  // Cumulative triangle areas for area-proportional picking.
  std::vector<double> cumulative_area;
  std::vector<std::size_t> triangle_of_entry;
  cumulative_area.reserve(mesh.triangles.size());
  double total_area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& corners = mesh.triangles[t];
    const Eigen::Vector3d a = vertexOf(mesh, corners[0]);
    const Eigen::Vector3d b = vertexOf(mesh, corners[1]);
    const Eigen::Vector3d c = vertexOf(mesh, corners[2]);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > 0.0))
      continue;
    total_area += area;
    cumulative_area.push_back(total_area);
    triangle_of_entry.push_back(t);
  }
  if (cumulative_area.empty()) {
    std::fprintf(
        stderr, "error: %s has no triangle of positive area\n", mesh_path.c_str());
    return 1;
  }
  const double spacing = std::sqrt(total_area / static_cast<double>(count));
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d high = -low;
  for (std::size_t v = 0; v < mesh.vertex_xyz.size() / 3; ++v) {
    low = low.cwiseMin(vertexOf(mesh, v));
    high = high.cwiseMax(vertexOf(mesh, v));
  }
  const double diagonal = (high - low).norm();
  const double sigma = noise_fraction * (noise_of_diagonal ? diagonal : spacing);

  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  Cloud samples;
  samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double target = uniform(generator) * total_area;
    const std::size_t entry = std::min<std::size_t>(
        std::upper_bound(cumulative_area.begin(), cumulative_area.end(), target) -
            cumulative_area.begin(),
        cumulative_area.size() - 1);
    const auto& corners = mesh.triangles[triangle_of_entry[entry]];
    const Eigen::Vector3d a = vertexOf(mesh, corners[0]);
    const Eigen::Vector3d b = vertexOf(mesh, corners[1]);
    const Eigen::Vector3d c = vertexOf(mesh, corners[2]);
    // Uniform on the triangle: the square root keeps the density even.
    const double root_u = std::sqrt(uniform(generator));
    const double v = uniform(generator);
    Eigen::Vector3d position =
        (1.0 - root_u) * a + root_u * (1.0 - v) * b + root_u * v * c;
    position +=
        sigma *
        Eigen::Vector3d(gaussian(generator), gaussian(generator), gaussian(generator));
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    pcl::PointNormal point;
    point.x = static_cast<float>(position.x());
    point.y = static_cast<float>(position.y());
    point.z = static_cast<float>(position.z());
    point.normal_x = static_cast<float>(normal.x());
    point.normal_y = static_cast<float>(normal.y());
    point.normal_z = static_cast<float>(normal.z());
    samples.push_back(point);
  }
  if (!pcl_ufm::samples::savePointCloudXYZ(output_path, samples, true, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  std::printf("points: %zu\ntriangles: %zu\narea: %.9g\nexpected spacing: %.6g\n"
              "bounding box diagonal: %.6g\nnoise sigma: %.6g\nseed: %llu\n",
              count,
              mesh.triangles.size(),
              total_area,
              spacing,
              diagonal,
              sigma,
              static_cast<unsigned long long>(seed));
  return 0;
}

int
scanToFile(const std::string& mesh_path,
           const std::string& output_path,
           const pcl_ufm::benchmark::ScanOptions& options)
{
  TriangleMesh mesh;
  std::string error;
  if (!pcl_ufm::benchmark::loadTriangleMesh(mesh_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl_ufm::benchmark::VirtualScan scan;
  if (!pcl_ufm::benchmark::scanMesh(mesh, options, scan, error)) {
    std::fprintf(stderr, "error: %s: %s\n", mesh_path.c_str(), error.c_str());
    return 1;
  }
  Cloud cloud;
  cloud.reserve(scan.positions.size());
  for (std::size_t i = 0; i < scan.positions.size(); ++i) {
    pcl::PointNormal point;
    point.getVector3fMap() = scan.positions[i].cast<float>();
    point.getNormalVector3fMap() = scan.normals[i].cast<float>();
    cloud.push_back(point);
  }
  if (!pcl_ufm::samples::savePointCloudXYZ(output_path, cloud, true, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  const std::size_t strays = scan.mixed_pixel_strays + scan.off_surface_strays;
  std::printf("triangles: %zu\nbounding box diagonal: %.6g\nviews: %zu\n",
              mesh.triangles.size(),
              scan.diagonal,
              scan.views.size());
  for (std::size_t v = 0; v < scan.views.size(); ++v) {
    const auto& view = scan.views[v];
    std::printf("view %zu: %zu points, %zu strays, direction %.4f %.4f %.4f\n",
                v,
                view.points,
                view.strays,
                view.direction.x(),
                view.direction.y(),
                view.direction.z());
  }
  std::printf("points: %zu\nstrays: %zu (mixed pixels %zu, off the surface %zu; the "
              "last %zu lines)\nall points: %zu\n",
              scan.positions.size() - strays,
              strays,
              scan.mixed_pixel_strays,
              scan.off_surface_strays,
              strays,
              scan.positions.size());
  // The spacing of one view's points on a surface facing it at the centre.
  const double centre_distance =
      (scan.views.front().scanner_position - scan.centre).norm();
  std::printf("raster: %zu x %zu pixels a view, %zu rays\npixel pitch: %.6g rad "
              "(spacing %.6g at the centre)\ngrazing limit: %.6g degrees\n"
              "range noise sigma: %.6g\nmisalignment: %.6g\nseed: %llu\n",
              scan.raster_side,
              scan.raster_side,
              scan.rays,
              scan.pixel_pitch,
              scan.pixel_pitch * centre_distance,
              options.grazing_degrees,
              options.range_noise * scan.diagonal,
              options.misalignment * scan.diagonal,
              static_cast<unsigned long long>(options.seed));
  return 0;
}

int
writeShape(const std::string& name, const std::string& output_path, double resolution)
{
  pcl_ufm::benchmark::ClosedShape shape;
  if (!pcl_ufm::benchmark::parseClosedShape(name, shape)) {
    std::fprintf(stderr, "error: unknown shape '%s' (see -h)\n", name.c_str());
    return 1;
  }
  TriangleMesh mesh;
  std::string error;
  if (!pcl_ufm::benchmark::makeClosedShape(shape, resolution, mesh, error)) {
    std::fprintf(stderr, "error: %s: %s\n", name.c_str(), error.c_str());
    return 1;
  }
  // The mesh is a truth: never write one that is not what it claims.
  const auto quality = pcl_ufm::computeMeshQuality(mesh.vertex_xyz, mesh.triangles);
  const long genus = pcl_ufm::benchmark::closedShapeGenus(shape);
  if (!quality.failure_message.empty() || !quality.watertight ||
      quality.self_intersecting_face_pairs != 0 || quality.genus != genus) {
    std::fprintf(stderr,
                 "error: %s at resolution %g is not a closed, self-intersection-free "
                 "mesh of genus %ld (watertight %d, self-intersecting face pairs %zu, "
                 "genus %ld) %s\n",
                 name.c_str(),
                 resolution,
                 genus,
                 static_cast<int>(quality.watertight),
                 quality.self_intersecting_face_pairs,
                 quality.genus,
                 quality.failure_message.c_str());
    return 1;
  }
  if (!pcl_ufm::benchmark::saveTriangleMesh(output_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  std::printf("shape: %s\nvertices: %zu\nfaces: %zu\nwatertight: yes\n"
              "self-intersecting face pairs: 0\ngenus: %ld\nresolution: %g\n",
              name.c_str(),
              mesh.vertex_xyz.size() / 3,
              mesh.triangles.size(),
              quality.genus,
              resolution);
  return 0;
}

} // namespace

int
main(int argc, char** argv)
{
  if (argc >= 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    printHelp(argv[0]);
    return 0;
  }
  const std::string mode = argc >= 2 ? argv[1] : "";
  // The positional arguments after the mode.
  int positional = 0;
  if (mode == "subsample" || mode == "surface")
    positional = 3;
  else if (mode == "scan" || mode == "shape")
    positional = 2;
  else if (argc >= 2) {
    std::fprintf(stderr, "error: unknown mode '%s' (see -h)\n", mode.c_str());
    return 1;
  }
  if (argc < 2 + positional || positional == 0) {
    printHelp(argv[0]);
    return 1;
  }
  std::size_t count = 0;
  if (positional == 3 && !parseCount(argv[3], count)) {
    std::fprintf(stderr, "error: bad point count '%s'\n", argv[3]);
    return 1;
  }
  std::uint64_t seed = 1;
  double noise_fraction = 0.1;
  bool noise_of_diagonal = false;
  pcl_ufm::benchmark::ScanOptions scan_options;
  double resolution = pcl_ufm::benchmark::kDefaultShapeResolution;
  for (int i = 2 + positional; i < argc; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "error: option %s needs a value\n", option.c_str());
      return 1;
    }
    const char* value = argv[++i];
    bool good = true;
    if (option == "-seed" && mode != "shape") {
      char* end = nullptr;
      seed = std::strtoull(value, &end, 10);
      good = end != value && *end == '\0';
    }
    else if ((option == "-noise" || option == "-noise_diagonal") && mode == "surface") {
      noise_of_diagonal = option == "-noise_diagonal";
      good = parseReal(value, noise_fraction);
    }
    else if (option == "-views" && mode == "scan")
      good = parseCount(value, scan_options.views);
    else if (option == "-points" && mode == "scan")
      good = parseCount(value, scan_options.points);
    else if (option == "-grazing" && mode == "scan")
      good = parseReal(value, scan_options.grazing_degrees) &&
             scan_options.grazing_degrees > 0.0 && scan_options.grazing_degrees < 90.0;
    else if (option == "-range_noise" && mode == "scan")
      good = parseReal(value, scan_options.range_noise);
    else if (option == "-misalign" && mode == "scan")
      good = parseReal(value, scan_options.misalignment);
    else if (option == "-strays" && mode == "scan")
      good = parseCount(value, scan_options.strays, true);
    else if (option == "-resolution" && mode == "shape")
      good = parseReal(value, resolution) && resolution >= 10.0;
    else {
      std::fprintf(stderr, "error: unknown option %s (see -h)\n", option.c_str());
      return 1;
    }
    if (!good) {
      std::fprintf(stderr, "error: bad value '%s' of %s\n", value, option.c_str());
      return 1;
    }
  }
  scan_options.seed = seed;
  try {
    if (mode == "subsample")
      return subsample(argv[2], count, argv[4], seed);
    if (mode == "surface")
      return sampleSurface(
          argv[2], count, argv[4], noise_fraction, noise_of_diagonal, seed);
    if (mode == "scan")
      return scanToFile(argv[2], argv[3], scan_options);
    return writeShape(argv[2], argv[3], resolution);
  }
  catch (const std::exception& exception) {
    std::fprintf(stderr, "error: %s\n", exception.what());
    return 1;
  }
}
