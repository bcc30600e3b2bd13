// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_bench_sample: makes the clouds of the scale sweep.
//   ufm_bench_sample subsample INPUT N OUTPUT.xyz [-seed S]
//     N points of INPUT drawn uniformly at random without replacement (normals kept).
//   ufm_bench_sample surface MESH N OUTPUT.xyz [-noise F | -noise_diagonal G] [-seed S]
//     N points sampled area-uniformly on MESH's triangles, each moved by isotropic
//     Gaussian noise of standard deviation F times the expected sample spacing
//     sqrt(area / N), or G times the diagonal of the mesh's bounding box; written with
//     the normal of its triangle.
#include "support/mesh_io.h"
#include "support/point_cloud_io.h"

#include <pcl/conversions.h>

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

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s subsample INPUT N OUTPUT.xyz [-seed S]\n"
      "       %s surface MESH N OUTPUT.xyz [-noise F | -noise_diagonal G]\n"
      "                  [-seed S]\n"
      "subsample: N points of INPUT uniformly at random without replacement.\n"
      "surface:   N points area-uniformly on MESH's triangles, plus isotropic\n"
      "           Gaussian noise of F x sqrt(area / N) (default F 0.1), or of G x\n"
      "           the bounding-box diagonal, with the triangle's normal.\n"
      "Seed default 1. Exit status 0 on success, 1 on bad arguments or files.\n",
      program,
      program);
}

bool
parseCount(const char* text, std::size_t& count)
{
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || value == 0)
    return false;
  count = static_cast<std::size_t>(value);
  return true;
}

int
subsample(const std::string& input_path,
          std::size_t count,
          const std::string& output_path,
          std::uint64_t seed)
{
  Cloud cloud;
  bool has_normals = false;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(input_path, cloud, has_normals, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  if (count > cloud.size()) {
    std::fprintf(stderr,
                 "error: %zu points asked of a cloud of %zu\n",
                 count,
                 cloud.size());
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

int
sampleSurface(const std::string& mesh_path,
              std::size_t count,
              const std::string& output_path,
              double noise_fraction,
              bool noise_of_diagonal,
              std::uint64_t seed)
{
  pcl::PolygonMesh mesh;
  std::string error;
  if (!pcl_ufm::samples::loadMesh(mesh_path, mesh, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);

  // Cumulative triangle areas for area-proportional picking.
  std::vector<double> cumulative_area;
  std::vector<std::size_t> triangle_of_entry;
  cumulative_area.reserve(mesh.polygons.size());
  double total_area = 0.0;
  for (std::size_t t = 0; t < mesh.polygons.size(); ++t) {
    const auto& corners = mesh.polygons[t].vertices;
    if (corners.size() != 3) {
      std::fprintf(stderr,
                   "error: polygon %zu of %s is not a triangle\n",
                   t,
                   mesh_path.c_str());
      return 1;
    }
    for (const auto corner : corners)
      if (corner < 0 || static_cast<std::size_t>(corner) >= vertices.size()) {
        std::fprintf(stderr,
                     "error: polygon %zu of %s has a bad index\n",
                     t,
                     mesh_path.c_str());
        return 1;
      }
    const Eigen::Vector3d a = vertices[corners[0]].getVector3fMap().cast<double>();
    const Eigen::Vector3d b = vertices[corners[1]].getVector3fMap().cast<double>();
    const Eigen::Vector3d c = vertices[corners[2]].getVector3fMap().cast<double>();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(area > 0.0))
      continue;
    total_area += area;
    cumulative_area.push_back(total_area);
    triangle_of_entry.push_back(t);
  }
  if (cumulative_area.empty()) {
    std::fprintf(stderr,
                 "error: %s has no triangle of positive area\n",
                 mesh_path.c_str());
    return 1;
  }
  const double spacing = std::sqrt(total_area / static_cast<double>(count));
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d high = -low;
  for (const auto& vertex : vertices) {
    low = low.cwiseMin(vertex.getVector3fMap().cast<double>());
    high = high.cwiseMax(vertex.getVector3fMap().cast<double>());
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
    const auto& corners = mesh.polygons[triangle_of_entry[entry]].vertices;
    const Eigen::Vector3d a = vertices[corners[0]].getVector3fMap().cast<double>();
    const Eigen::Vector3d b = vertices[corners[1]].getVector3fMap().cast<double>();
    const Eigen::Vector3d c = vertices[corners[2]].getVector3fMap().cast<double>();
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
              mesh.polygons.size(),
              total_area,
              spacing,
              diagonal,
              sigma,
              static_cast<unsigned long long>(seed));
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
  if (argc < 5) {
    printHelp(argv[0]);
    return 1;
  }
  const std::string mode = argv[1];
  std::size_t count = 0;
  if (!parseCount(argv[3], count)) {
    std::fprintf(stderr, "error: bad point count '%s'\n", argv[3]);
    return 1;
  }
  std::uint64_t seed = 1;
  double noise_fraction = 0.1;
  bool noise_of_diagonal = false;
  for (int i = 5; i < argc; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "error: option %s needs a value\n", option.c_str());
      return 1;
    }
    char* end = nullptr;
    if (option == "-seed") {
      seed = std::strtoull(argv[++i], &end, 10);
    }
    else if ((option == "-noise" || option == "-noise_diagonal") && mode == "surface") {
      noise_of_diagonal = option == "-noise_diagonal";
      noise_fraction = std::strtod(argv[++i], &end);
      if (!(noise_fraction >= 0.0))
        end = argv[i];
    }
    else {
      std::fprintf(stderr, "error: unknown option %s (see -h)\n", option.c_str());
      return 1;
    }
    if (end == argv[i] || *end != '\0') {
      std::fprintf(stderr, "error: bad value '%s' of %s\n", argv[i], option.c_str());
      return 1;
    }
  }
  try {
    if (mode == "subsample")
      return subsample(argv[2], count, argv[4], seed);
    if (mode == "surface")
      return sampleSurface(
          argv[2], count, argv[4], noise_fraction, noise_of_diagonal, seed);
  } catch (const std::exception& exception) {
    std::fprintf(stderr, "error: %s\n", exception.what());
    return 1;
  }
  std::fprintf(stderr, "error: unknown mode '%s' (see -h)\n", mode.c_str());
  return 1;
}
