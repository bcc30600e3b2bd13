// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_pipeline INPUT OUTPUT [options]: a PCL pipeline from a raw scan to a mesh file:
// load, outlier removal, UmbrellaFacetMatching, optional smoothing, save, report.
#include "support/local_density_outlier_removal.h"
#include "support/mesh_io.h"
#include "support/mesh_smoothing.h"
#include "support/point_cloud_io.h"
#include "support/point_type_dispatch.h"
#include "support/reconstruction_options.h"
#include "support/reconstruction_report.h"

#include <pcl_ufm/umbrella_facet_matching.h>

#include <pcl/console/parse.h>
#include <pcl/console/time.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/conversions.h>

#include <cstdio>
#include <string>

namespace {

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s INPUT OUTPUT [options]\n"
      "A raw scan to a watertight mesh: outlier removal (the paper assumes outliers\n"
      "removed, noise kept), enhanced Umbrella Facet Matching, optional smoothing,\n"
      "then the mesh file and a report.\n"
      "  INPUT   .pcd, .ply (ascii/binary, float/double), .xyz/.txt, .obj (v lines)\n"
      "  OUTPUT  .ply (binary), .obj, .vtk, .stl or .off, by extension\n"
      "Outlier removal:\n"
      "  -outliers local|statistical|none\n"
      "                      local (default): a point is an outlier when its mean\n"
      "                      distance to its neighbours is over -density_ratio times\n"
      "                      its neighbours' median one (sparse surface stays);\n"
      "                      statistical: pcl::StatisticalOutlierRemoval, beyond\n"
      "                      -std_dev standard deviations of the whole cloud's mean\n"
      "                      distance; none: every point is kept\n"
      "  -mean_k K           neighbours whose mean distance is tested, K >= 1\n"
      "                      (default 16)\n"
      "  -density_ratio F    local: the ratio, F > 1 (default 2)\n"
      "  -std_dev F          statistical: the deviations, F > 0 (default 2)\n"
      "Smoothing (moves the vertices: the mesh no longer interpolates the points):\n"
      "  -smooth N           N Taubin lambda|mu umbrella passes, boundary vertices\n"
      "                      fixed, triangles unchanged (default 0: off)\n"
      "Reconstruction:\n"
      "%s"
      "Output:\n"
      "  -quality 0|1        1: report self-intersections and creased edges too\n"
      "                      (default 1)\n"
      "  -ascii              write .ply as ascii (default binary)\n"
      "  -h                  this help\n"
      "Prints the report of ufm_reconstruct plus 'input points', 'outliers removed',\n"
      "'smoothing passes' and the stage times. The output's vertices are the points\n"
      "kept by the outlier removal. Exit status 0 on success, 1 on bad arguments or\n"
      "files, 2 when the cloud cannot be meshed.\n",
      program,
      pcl_ufm::samples::reconstructionOptionsHelp());
}

enum class OutlierFilter { local, statistical, none };

/** The filter that -outliers \a name names; false for an unknown name. */
bool
parseOutlierFilter(const std::string& name, OutlierFilter& filter)
{
  if (name == "local")
    filter = OutlierFilter::local;
  else if (name == "statistical")
    filter = OutlierFilter::statistical;
  else if (name == "none")
    filter = OutlierFilter::none;
  else
    return false;
  return true;
}

struct PipelineOptions {
  OutlierFilter outliers = OutlierFilter::local;
  int mean_k = 16;
  double density_ratio = 2.0;
  double std_dev = 2.0;
  int smoothing_passes = 0;
  bool with_geometry = true;
  bool ascii = false;
  pcl_ufm::Parameters parameters;
};

template <typename PointT>
int
reconstructSmoothAndSave(const typename pcl::PointCloud<PointT>::Ptr& cloud,
                         const PipelineOptions& options,
                         const std::string& output_path,
                         std::size_t input_points,
                         std::size_t out_of_range_values,
                         double seconds_read,
                         double seconds_filter)
{
  pcl::UmbrellaFacetMatching<PointT> ufm;
  ufm.setParameters(options.parameters);
  ufm.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  ufm.reconstruct(mesh);
  const pcl_ufm::ReconstructionStatistics& statistics = ufm.getStatistics();
  if (statistics.failed()) {
    std::fprintf(stderr,
                 "error: cannot mesh this cloud: %s\n",
                 statistics.failure_message.c_str());
    return 2;
  }
  const std::vector<pcl_ufm::Triangle> faces =
      pcl_ufm::samples::toTriangles(mesh.polygons);

  pcl::console::TicToc smoothing_timer;
  smoothing_timer.tic();
  if (options.smoothing_passes > 0) {
    // The smoothed positions replace the mesh's cloud; every other field stays.
    pcl::PointCloud<PointT> vertices = *cloud;
    pcl_ufm::samples::smoothMesh(&vertices[0].x,
                                 vertices.size(),
                                 sizeof(PointT) / sizeof(float),
                                 faces,
                                 options.smoothing_passes);
    pcl::toPCLPointCloud2(vertices, mesh.cloud);
    *cloud = vertices;
  }
  const double seconds_smoothing = smoothing_timer.toc() / 1000.0;

  pcl_ufm::PointView view;
  view.xyz = &(*cloud)[0].x;
  view.count = cloud->size();
  view.stride_bytes = sizeof(PointT);
  const pcl_ufm::MeshQuality quality =
      pcl_ufm::samples::measureMesh(view, faces, options.with_geometry);

  pcl::console::TicToc write_timer;
  write_timer.tic();
  std::string error;
  if (!pcl_ufm::samples::saveMesh(output_path, mesh, error, options.ascii)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  std::printf("input points: %zu\n", input_points);
  std::printf("outliers removed: %zu\n", input_points - cloud->size());
  std::printf("smoothing passes: %d\n", options.smoothing_passes);
  pcl_ufm::samples::printReconstructionReport(statistics,
                                              quality,
                                              options.with_geometry,
                                              cloud->size(),
                                              out_of_range_values,
                                              seconds_read,
                                              write_timer.toc() / 1000.0);
  std::printf("time outlier removal s: %.4f\n", seconds_filter);
  std::printf("time smoothing s: %.4f\n", seconds_smoothing);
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

  if (pcl::console::find_argument(argc, argv, "-sor") >= 0) {
    std::fprintf(stderr,
                 "error: -sor is replaced by -outliers (-sor 0 is -outliers none, -sor "
                 "1 is -outliers statistical; see -h)\n");
    return 1;
  }
  PipelineOptions options;
  int quality = 1;
  std::string outliers = "local";
  pcl::console::parse_argument(argc, argv, "-outliers", outliers);
  pcl::console::parse_argument(argc, argv, "-mean_k", options.mean_k);
  pcl::console::parse_argument(argc, argv, "-density_ratio", options.density_ratio);
  pcl::console::parse_argument(argc, argv, "-std_dev", options.std_dev);
  pcl::console::parse_argument(argc, argv, "-smooth", options.smoothing_passes);
  pcl::console::parse_argument(argc, argv, "-quality", quality);
  options.ascii = pcl::console::find_switch(argc, argv, "-ascii");
  if (!pcl_ufm::samples::parseReconstructionOptions(argc, argv, options.parameters) ||
      !parseOutlierFilter(outliers, options.outliers) || options.mean_k < 1 ||
      !(options.density_ratio > 1.0) || !(options.std_dev > 0.0) ||
      options.smoothing_passes < 0 || (quality != 0 && quality != 1)) {
    std::fprintf(stderr, "error: bad option value (see -h)\n");
    return 1;
  }
  options.with_geometry = quality == 1;
  // Fail before the work when the output cannot be written in this format.
  const std::string extension = pcl_ufm::samples::fileExtension(output_path);
  if (extension != ".ply" && extension != ".obj" && extension != ".vtk" &&
      extension != ".stl" && extension != ".off") {
    std::fprintf(stderr,
                 "error: unknown output extension '%s' of %s (use .ply, .obj, .vtk, "
                 ".stl or .off)\n",
                 extension.c_str(),
                 output_path.c_str());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic();
  pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr scan(
      new pcl::PointCloud<pcl::PointXYZRGBNormal>);
  pcl_ufm::samples::PointFields fields;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(input_path, *scan, fields, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  const double seconds_read = timer.toc() / 1000.0;
  pcl_ufm::samples::warnOutOfRangeValues(
      input_path, fields.out_of_range_values, "their points are skipped");

  timer.tic();
  pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr cleaned(
      new pcl::PointCloud<pcl::PointXYZRGBNormal>);
  if (options.outliers == OutlierFilter::local) {
    pcl_ufm::samples::LocalDensityOutlierRemoval<pcl::PointXYZRGBNormal> outliers;
    outliers.setInputCloud(scan);
    outliers.setMeanK(options.mean_k);
    outliers.setDensityRatioThresh(options.density_ratio);
    outliers.filter(*cleaned);
  }
  else if (options.outliers == OutlierFilter::statistical) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZRGBNormal> outliers;
    outliers.setInputCloud(scan);
    outliers.setMeanK(options.mean_k);
    outliers.setStddevMulThresh(options.std_dev);
    outliers.filter(*cleaned);
  }
  else {
    *cleaned = *scan;
  }
  const double seconds_filter = timer.toc() / 1000.0;

  return pcl_ufm::samples::withFittingPointType(
      *cleaned, fields, [&](const auto& typed) {
        using PointT = typename std::decay_t<decltype(*typed)>::PointType;
        return reconstructSmoothAndSave<PointT>(typed,
                                                options,
                                                output_path,
                                                scan->size(),
                                                fields.out_of_range_values,
                                                seconds_read,
                                                seconds_filter);
      });
}
