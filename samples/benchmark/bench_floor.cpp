// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_bench_floor [-threads N] [-repeat R] [-close 0|1] CLOUD...: the cost of the whole
// reconstruction against its floor, CGAL's single-threaded 3D Delaunay construction of
// the same points, measured side by side in one run (issue 5). Each measurement runs in
// a child process of its own (a process's peak memory never goes down); the fastest of
// R runs counts, since other work on the machine only ever slows a run down. -close 0
// measures the matching without the closing, the part of the method the paper has.
#include "support/point_cloud_io.h"
#include "support/reconstruction_report.h"

#include <pcl_ufm/umbrella_facet_matching.h>

#include <pcl/common/io.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Figures = std::map<std::string, double>;
using Clock = std::chrono::steady_clock;

using pcl_ufm::samples::StageField;

/** The stages of the tables: those between the preparation and the total. */
const std::vector<StageField> kStages(std::begin(pcl_ufm::samples::kStageFields) + 1,
                                      std::end(pcl_ufm::samples::kStageFields) - 1);

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s [-threads N] [-repeat R] [-close 0|1] CLOUD...\n"
      "Per cloud (.xyz, .ply, .pcd): CGAL's 3D Delaunay construction alone (one\n"
      "thread: the floor) and pcl::UmbrellaFacetMatching with default settings on N\n"
      "threads (default 2), each in a child process, the fastest of R runs (default\n"
      "3). Prints 'key: value' lines per cloud, then a Markdown table: both times,\n"
      "their ratio, the reconstruction's stages, CPU time and peak memory; and a\n"
      "second: each stage's processor seconds (all threads) and the cores it kept "
      "busy.\n"
      "-close 0: the reconstruction without its closing (the matching alone; the mesh\n"
      "is then not watertight), to see what the closing costs (default 1).\n",
      program);
}

double
peakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // Linux: kilobytes
}

double
cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double
secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/** The floor: CGAL's Delaunay of the points, range insertion (spatially sorted). */
Figures
measureDelaunay(const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud)
    points.emplace_back(p.x, p.y, p.z);
  const double cpu_before = cpuSeconds();
  const auto start = Clock::now();
  CGAL::Delaunay_triangulation_3<Kernel> triangulation(points.begin(), points.end());
  Figures figures;
  figures["seconds"] = secondsSince(start);
  figures["cpu seconds"] = cpuSeconds() - cpu_before;
  figures["cells"] = static_cast<double>(triangulation.number_of_finite_cells());
  figures["peak mb"] = peakMegabytes();
  return figures;
}

Figures
measureReconstruction(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                      unsigned int threads,
                      bool close)
{
  pcl::UmbrellaFacetMatching<pcl::PointXYZ> ufm;
  ufm.setInputCloud(cloud);
  pcl_ufm::Parameters parameters;
  parameters.close_holes = close;
  ufm.setParameters(parameters);
  ufm.setNumberOfThreads(threads);
  pcl::PolygonMesh mesh;
  const double cpu_before = cpuSeconds();
  const auto start = Clock::now();
  ufm.reconstruct(mesh);
  Figures figures;
  figures["seconds"] = secondsSince(start);
  figures["cpu seconds"] = cpuSeconds() - cpu_before;
  figures["peak mb"] = peakMegabytes();
  const pcl_ufm::ReconstructionStatistics& s = ufm.getStatistics();
  figures["failed"] = s.failed() ? 1.0 : 0.0;
  figures["triangles"] = static_cast<double>(mesh.polygons.size());
  figures["matching percentage"] = s.matching_percentage;
  figures["guard estimate mb"] =
      static_cast<double>(s.memory_estimate_bytes) / 1048576.0;
  figures["unclosed points"] = static_cast<double>(s.unclosed_points);
  figures["stage preparation"] = s.seconds.preparation;
  for (const StageField& stage : kStages) {
    figures[std::string("stage ") + stage.name] = s.seconds.*stage.member;
    figures[std::string("cpu stage ") + stage.name] = s.cpu_seconds.*stage.member;
  }
  figures["stage total"] = s.seconds.total;
  return figures;
}

/** Runs \a measure in a child process and reads its figures back through a pipe. */
template <typename Measure>
bool
inChild(Measure measure, Figures& figures)
{
  int channel[2];
  if (pipe(channel) != 0)
    return false;
  const pid_t child = fork();
  if (child < 0)
    return false;
  if (child == 0) {
    close(channel[0]);
    std::ostringstream text;
    text.precision(17);
    for (const auto& [key, value] : measure())
      text << key << '=' << value << '\n';
    const std::string bytes = text.str();
    std::size_t written = 0;
    while (written < bytes.size()) {
      const ssize_t n =
          write(channel[1], bytes.data() + written, bytes.size() - written);
      if (n <= 0)
        _exit(1);
      written += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(channel[1]);
  std::string bytes;
  char buffer[4096];
  ssize_t n;
  while ((n = read(channel[0], buffer, sizeof buffer)) > 0)
    bytes.append(buffer, static_cast<std::size_t>(n));
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return false;
  std::istringstream lines(bytes);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t equals = line.find('=');
    if (equals != std::string::npos)
      figures[line.substr(0, equals)] = std::strtod(line.c_str() + equals + 1, nullptr);
  }
  return !figures.empty();
}

/** The fastest of \a repeat child runs. */
template <typename Measure>
bool
fastestOf(int repeat, Measure measure, Figures& fastest)
{
  for (int run = 0; run < repeat; ++run) {
    Figures figures;
    if (!inChild(measure, figures))
      return false;
    if (fastest.empty() || figures["seconds"] < fastest["seconds"])
      fastest = figures;
  }
  return true;
}

struct Row {
  std::string cloud;
  std::size_t points = 0;
  double baseline_mb = 0.0;
  Figures delaunay, ufm;
};

} // namespace

int
main(int argc, char** argv)
{
  unsigned int threads = 2;
  int repeat = 3;
  bool close = true;
  std::vector<std::string> clouds;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "-h" || argument == "--help") {
      printHelp(argv[0]);
      return 0;
    }
    if (argument == "-close" && i + 1 < argc) {
      const std::string value = argv[++i];
      if (value != "0" && value != "1") {
        std::fprintf(
            stderr, "error: bad value '%s' of -close (0 or 1)\n", value.c_str());
        return 1;
      }
      close = value == "1";
      continue;
    }
    if ((argument == "-threads" || argument == "-repeat") && i + 1 < argc) {
      char* end = nullptr;
      const long value = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || value < (argument == "-threads" ? 0 : 1)) {
        std::fprintf(
            stderr, "error: bad value '%s' of %s\n", argv[i], argument.c_str());
        return 1;
      }
      if (argument == "-threads")
        threads = static_cast<unsigned int>(value);
      else
        repeat = static_cast<int>(value);
      continue;
    }
    if (argument[0] == '-') {
      std::fprintf(stderr, "error: unknown option %s (see -h)\n", argument.c_str());
      return 1;
    }
    clouds.push_back(argument);
  }
  if (clouds.empty()) {
    printHelp(argv[0]);
    return 1;
  }

  std::vector<Row> rows;
  for (const std::string& path : clouds) {
    pcl::PointCloud<pcl::PointNormal> loaded;
    pcl_ufm::samples::PointFields fields;
    std::string error;
    if (!pcl_ufm::samples::loadPointCloud(path, loaded, fields, error)) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return 1;
    }
    pcl_ufm::samples::warnOutOfRangeValues(
        path, fields.out_of_range_values, "their points are skipped");
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::copyPointCloud(loaded, *cloud);
    pcl::PointCloud<pcl::PointNormal>().swap(loaded);
    Row row;
    row.cloud = path.substr(path.find_last_of('/') + 1);
    row.points = cloud->size();
    row.baseline_mb = peakMegabytes();
    if (!fastestOf(
            repeat, [&] { return measureDelaunay(*cloud); }, row.delaunay) ||
        !fastestOf(
            repeat,
            [&] { return measureReconstruction(cloud, threads, close); },
            row.ufm)) {
      std::fprintf(stderr, "error: a measurement of %s failed\n", path.c_str());
      return 1;
    }
    std::printf("cloud: %s\npoints: %zu\nthreads: %u\nclosing: %s\n",
                path.c_str(),
                row.points,
                threads,
                close ? "yes" : "no");
    std::printf("delaunay seconds: %.4f\n", row.delaunay["seconds"]);
    for (const auto& [key, value] : row.ufm)
      std::printf("ufm %s: %.4f\n", key.c_str(), value);
    std::printf("ratio ufm / delaunay: %.3f\n\n",
                row.ufm["seconds"] / row.delaunay["seconds"]);
    std::fflush(stdout);
    rows.push_back(row);
  }

  std::printf("| cloud | points | Delaunay alone s | UFM s (%u threads%s) | ratio | "
              "UFM cpu s | "
              "Delaunay+Gabriel | extraction | geometric index | initial umbrellas | "
              "iterations | closing | output | peak MB Delaunay | peak MB UFM | guard "
              "estimate MB | UFM bytes/point |\n",
              threads,
              close ? "" : ", no closing");
  std::printf(
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
      "---:|---:|\n");
  for (Row& row : rows) {
    Figures& u = row.ufm;
    std::printf(
        "| %s | %zu | %.3f | %.3f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f "
        "| %.3f | %.3f | %.0f | %.0f | %.0f | %.0f |\n",
        row.cloud.c_str(),
        row.points,
        row.delaunay["seconds"],
        u["seconds"],
        u["seconds"] / row.delaunay["seconds"],
        u["cpu seconds"],
        u["stage delaunay"],
        u["stage extraction"],
        u["stage geometric index"],
        u["stage initial umbrellas"],
        u["stage iterations"],
        u["stage closing"],
        u["stage output"],
        row.delaunay["peak mb"],
        u["peak mb"],
        u["guard estimate mb"],
        (u["peak mb"] - row.baseline_mb) * 1048576.0 / static_cast<double>(row.points));
  }
  // Where the threads idle: each stage's processor seconds (all threads) and, in
  // brackets, the cores it kept busy (processor over wall seconds).
  std::printf("\n| cloud | UFM cpu s (cores) |");
  for (const StageField& stage : kStages)
    std::printf(" %s cpu s (cores) |", stage.name);
  std::printf("\n|---|---:|");
  for (std::size_t i = 0; i < kStages.size(); ++i)
    std::printf("---:|");
  std::printf("\n");
  const auto cores = [](double cpu, double wall) {
    return wall > 0.0 ? cpu / wall : 0.0;
  };
  for (Row& row : rows) {
    Figures& u = row.ufm;
    std::printf("| %s | %.3f (%.2f) |",
                row.cloud.c_str(),
                u["cpu seconds"],
                cores(u["cpu seconds"], u["seconds"]));
    for (const StageField& stage : kStages) {
      const double cpu = u[std::string("cpu stage ") + stage.name];
      std::printf(
          " %.3f (%.2f) |", cpu, cores(cpu, u[std::string("stage ") + stage.name]));
    }
    std::printf("\n");
  }
  return 0;
}
