// SPDX-License-Identifier: GPL-3.0-or-later
// ufm_bench_method METHOD INPUT OUTPUT_MESH: runs one reconstruction method on one
// cloud in this process and prints what it cost, one 'key: value' per line. The
// benchmark driver runs it once per method in a child process of its own, since a
// process's peak memory never goes down.
#include "benchmark_methods.h"
#include "support/mesh_io.h"
#include "support/point_cloud_io.h"

#include <pcl_ufm/umbrella_facet_matching.h>

#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/poisson.h>
#include <pcl/conversions.h>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/bounding_box.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Scale_space_reconstruction_3/Advancing_front_mesher.h>
#include <CGAL/Scale_space_reconstruction_3/Jet_smoother.h>
#include <CGAL/Scale_space_surface_reconstruction_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <new>
#include <queue>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/** Neighbours used to estimate (and orient) normals where the file has none. */
constexpr int kNormalNeighbours = 16;
/** GP3 search radius in multiples of the median nearest-neighbour spacing. */
constexpr double kGreedySpacingMultiple = 3.0;
/** Octree depth of the Poisson reconstruction (PCL's default). */
constexpr int kPoissonDepth = 8;
/** Jet smoothing passes of the scale-space reconstruction before its meshing (CGAL's
 * scale-space manual and reconstruction tutorial: 4). Each pass projects every point
 * onto a degree-2 jet fitted to its 12 nearest neighbours (Jet_smoother's defaults),
 * so the scale follows the cloud's own density. */
constexpr std::size_t kScaleSpaceIterations = 4;
/** Jet_smoother's default neighbourhood (the point itself included): a cloud of fewer
 * distinct points gives no jet its full neighbourhood. */
constexpr std::size_t kJetNeighbours = 12;
/** Alpha of the wrap (the radius of the ball that must not pass between the input
 * points; a length in the cloud's units) in multiples of the median nearest-neighbour
 * spacing. Random and scanned samplings have gaps several times their median spacing,
 * and a ball that slips through them wraps both sides of the surface at many times the
 * cost: on the 100k Igea samples 5 gave genus 1 and 208k faces in 32 s, 6 genus 0 and
 * 34k faces in 4 s; on the uneven gargoyle and lord_quas scans 6 still gave genus 15
 * and 8, 8 gave 7 and 5. At 8 the shared clouds of 57k to 100k points span 49 to 86
 * alphas (CGAL's examples: alpha = bounding box diagonal / 20 to / 300). */
constexpr double kWrapAlphaSpacingMultiple = 8.0;
/** Offset of the wrap (its vertices' distance from the points) as a fraction of
 * alpha: CGAL's default, alpha / 30, which leaves alpha the level of detail. */
constexpr double kWrapOffsetFraction = 1.0 / 30.0;

void
printHelp(const char* program)
{
  std::printf(
      "Usage: %s METHOD INPUT OUTPUT_MESH\n"
      "Runs one surface reconstruction method on one cloud and prints 'key: value'\n"
      "lines: method, points, faces, seconds (the reconstruction only, from the "
      "loaded\n"
      "cloud to the finished triangles; reading and writing excluded), peak memory mb\n"
      "(getrusage maximum resident set size of this process at the end) and the\n"
      "method's own figures.\n"
      "  METHOD       delaunay  CGAL 3D Delaunay triangulation alone (the floor; "
      "writes\n"
      "                         no mesh; faces = finite Delaunay facets)\n"
      "               ufm       pcl::UmbrellaFacetMatching, default parameters\n"
      "               afsr      CGAL advancing front surface reconstruction, defaults\n"
      "               gp3       pcl::GreedyProjectionTriangulation, radius 3x spacing\n"
      "               poisson   pcl::Poisson, depth 8\n"
      "               scale_space  CGAL scale-space reconstruction: 4 jet smoothing\n"
      "                         passes (12 neighbours), advancing front mesher on the\n"
      "                         smoothed points, faces on the input points; defaults\n"
      "               alpha_wrap  CGAL::alpha_wrap_3 of the points: alpha 8 x the\n"
      "                         median nearest-neighbour spacing, offset alpha / 30\n"
      "                         (lengths in the cloud's units); new vertices\n"
      "  INPUT        .pcd, .ply, .xyz/.txt (x y z [nx ny nz])\n"
      "  OUTPUT_MESH  written by extension (.ply binary, .obj, .vtk, .stl, .off)\n"
      "gp3 and poisson use the file's normals when it has them; else normals are\n"
      "estimated from 16 neighbours (poisson: oriented by a minimum spanning tree).\n"
      "scale_space needs at least 12 distinct finite points, not all collinear\n"
      "(exact duplicates are merged first); alpha_wrap needs two distinct points\n"
      "(it wraps coplanar and collinear points in a thin closed volume).\n"
      "Exit status 0 on success, 1 on bad arguments, files or a failed method.\n",
      program);
}

/** CPU seconds (user and system) of all threads of this process so far. */
double
processCpuSeconds()
{
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0)
    return NAN;
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double
peakMemoryMegabytes()
{
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0)
    return -1.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // Linux: kilobytes
}

class WallTimer {
 public:
  WallTimer() : start_(std::chrono::steady_clock::now()) {}

  double
  seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

bool
isFinitePoint(const pcl::PointNormal& point)
{
  return std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z);
}

bool
hasFiniteNormal(const pcl::PointNormal& point)
{
  return std::isfinite(point.normal_x) && std::isfinite(point.normal_y) &&
         std::isfinite(point.normal_z);
}

/** What one method produced, besides the timing. */
struct MethodOutcome {
  /** Triangles; vertex indices point into mesh_vertices (or into the input cloud when
   * mesh_vertices is empty). */
  std::vector<pcl::Vertices> polygons;
  /** New vertices (Poisson); empty when the mesh is on the input points. */
  Cloud mesh_vertices;
  std::size_t faces = 0;
  bool writes_mesh = true;
  /** Further 'key: value' figures of the method. */
  std::vector<std::pair<std::string, std::string>> figures;
};

void
addFigure(MethodOutcome& outcome, const std::string& key, double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", value);
  outcome.figures.emplace_back(key, text);
}

void
addFigure(MethodOutcome& outcome, const std::string& key, std::size_t value)
{
  outcome.figures.emplace_back(key, std::to_string(value));
}

/** Finite points as (point, input index) pairs for CGAL's range insertion. */
std::vector<std::pair<Kernel::Point_3, std::size_t>>
finitePointsWithIndices(const Cloud& cloud)
{
  std::vector<std::pair<Kernel::Point_3, std::size_t>> points;
  points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (isFinitePoint(cloud[i]))
      points.emplace_back(Kernel::Point_3(cloud[i].x, cloud[i].y, cloud[i].z), i);
  return points;
}

bool
runDelaunay(const Cloud& cloud, MethodOutcome& outcome, std::string& error)
{
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
  using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase>;
  using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

  const auto points = finitePointsWithIndices(cloud);
  Delaunay triangulation(points.begin(), points.end()); // spatially sorted, sequential
  if (triangulation.dimension() < 3) {
    error = "the Delaunay triangulation has dimension " +
            std::to_string(triangulation.dimension()) +
            " (coplanar or collinear input)";
    return false;
  }
  outcome.faces = triangulation.number_of_finite_facets();
  outcome.writes_mesh = false;
  addFigure(outcome, "delaunay vertices", triangulation.number_of_vertices());
  addFigure(outcome, "delaunay cells", triangulation.number_of_finite_cells());
  return true;
}

bool
runUmbrellaFacetMatching(const Cloud& cloud, MethodOutcome& outcome, std::string& error)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(cloud, *points);
  pcl::UmbrellaFacetMatching<pcl::PointXYZ> ufm; // default parameters: all cores
  ufm.setInputCloud(points);
  ufm.reconstruct(outcome.polygons);
  const pcl_ufm::ReconstructionStatistics& statistics = ufm.getStatistics();
  if (statistics.failed()) {
    error = "UmbrellaFacetMatching failed: " + statistics.failure_message;
    return false;
  }
  outcome.faces = outcome.polygons.size();
  // The library's rule for number_of_threads = 0: one thread per core.
  const unsigned int requested = ufm.getNumberOfThreads();
  const unsigned int hardware = std::thread::hardware_concurrency();
  const std::size_t threads = requested > 0 ? requested : (hardware > 0 ? hardware : 1);
  addFigure(outcome, "threads", threads);
  addFigure(outcome, "matching percentage", statistics.matching_percentage);
  addFigure(outcome, "iterations", static_cast<std::size_t>(statistics.iterations));
  addFigure(outcome, "unclosed points", statistics.unclosed_points);
  addFigure(outcome, "time delaunay s", statistics.seconds.delaunay);
  addFigure(outcome, "time total s", statistics.seconds.total);
  return true;
}

/** The finite points of \a cloud in input order, and the input index of each; with
 * \a merge_duplicates, of each set of exact duplicates only the lowest index. */
void
finitePointsInOrder(const Cloud& cloud,
                    bool merge_duplicates,
                    std::vector<Kernel::Point_3>& points,
                    std::vector<std::size_t>& input_index)
{
  input_index.clear();
  input_index.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (isFinitePoint(cloud[i]))
      input_index.push_back(i);
  if (merge_duplicates) {
    auto position = [&](std::size_t i) {
      return std::make_tuple(cloud[i].x, cloud[i].y, cloud[i].z);
    };
    std::vector<std::size_t> by_position = input_index;
    // Stable: the lowest index leads each set of duplicates.
    std::stable_sort(
        by_position.begin(), by_position.end(), [&](std::size_t a, std::size_t b) {
          return position(a) < position(b);
        });
    std::vector<char> is_duplicate(cloud.size(), 0);
    for (std::size_t k = 1; k < by_position.size(); ++k)
      if (position(by_position[k]) == position(by_position[k - 1]))
        is_duplicate[by_position[k]] = 1;
    input_index.erase(
        std::remove_if(input_index.begin(),
                       input_index.end(),
                       [&](std::size_t i) { return is_duplicate[i] != 0; }),
        input_index.end());
  }
  points.clear();
  points.reserve(input_index.size());
  for (const std::size_t i : input_index)
    points.emplace_back(cloud[i].x, cloud[i].y, cloud[i].z);
}

/** The dimension of the affine hull of \a points (-1 when empty, else 0 to 3), by
 * exact predicates. */
int
affineDimension(const std::vector<Kernel::Point_3>& points)
{
  if (points.empty())
    return -1;
  const Kernel::Point_3& first = points.front();
  const auto second =
      std::find_if(points.begin(), points.end(), [&](const Kernel::Point_3& p) {
        return p != first;
      });
  if (second == points.end())
    return 0;
  const auto third =
      std::find_if(points.begin(), points.end(), [&](const Kernel::Point_3& p) {
        return !CGAL::collinear(first, *second, p);
      });
  if (third == points.end())
    return 1;
  const auto fourth =
      std::find_if(points.begin(), points.end(), [&](const Kernel::Point_3& p) {
        return !CGAL::coplanar(first, *second, *third, p);
      });
  return fourth == points.end() ? 2 : 3;
}

/** Triangles on positions of \a input_index (CGAL's index triples) as polygons on the
 * input cloud. */
bool
facetsOnInputPoints(const std::vector<std::array<std::size_t, 3>>& facets,
                    const std::vector<std::size_t>& input_index,
                    const char* method_name,
                    MethodOutcome& outcome,
                    std::string& error)
{
  outcome.polygons.resize(facets.size());
  for (std::size_t f = 0; f < facets.size(); ++f) {
    outcome.polygons[f].vertices.resize(3);
    for (int k = 0; k < 3; ++k) {
      if (facets[f][k] >= input_index.size()) {
        error = std::string(method_name) + " returned an index out of range";
        return false;
      }
      outcome.polygons[f].vertices[k] =
          static_cast<pcl::index_t>(input_index[facets[f][k]]);
    }
  }
  outcome.faces = facets.size();
  return true;
}

bool
runAdvancingFront(const Cloud& cloud, MethodOutcome& outcome, std::string& error)
{
  std::vector<Kernel::Point_3> points;
  std::vector<std::size_t> input_index;
  finitePointsInOrder(cloud, false, points, input_index);
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(
      points.begin(), points.end(), std::back_inserter(facets));
  if (!facetsOnInputPoints(facets, input_index, "advancing front", outcome, error))
    return false;
  addFigure(outcome, "threads", std::size_t{1});
  return true;
}

/** Scale-space reconstruction in the configuration of CGAL's reconstruction tutorial:
 * Jet_smoother passes, then Advancing_front_mesher on the smoothed points, and the
 * facets put back on the original points (the smoothing keeps the points' order), so
 * the mesh interpolates the input. The advancing front mesher rather than the default
 * alpha-shape one: it gives one oriented 2-manifold surface (with boundary where the
 * scan has holes) where the alpha-shape mesher gives an outward and an inward shell,
 * and it needs no radius. All at CGAL's defaults (no bound on the facet length: the
 * tutorial's 0.5 is in its data's units), as afsr: the two rows differ by the
 * smoothing alone. */
bool
runScaleSpace(const Cloud& cloud, MethodOutcome& outcome, std::string& error)
{
  using Reconstruction = CGAL::Scale_space_surface_reconstruction_3<Kernel>;
  using Smoother = CGAL::Scale_space_reconstruction_3::Jet_smoother<Kernel>;
  using Mesher = CGAL::Scale_space_reconstruction_3::Advancing_front_mesher<Kernel>;

  // A jet fitted to coincident points divides by their zero extent (a crash in
  // CGAL 5.5's SVD): exact duplicates are merged first.
  std::vector<Kernel::Point_3> points;
  std::vector<std::size_t> input_index;
  finitePointsInOrder(cloud, true, points, input_index);
  if (points.size() < kJetNeighbours) {
    error = "the jet smoothing needs at least " + std::to_string(kJetNeighbours) +
            " distinct finite points, the cloud has " + std::to_string(points.size());
    return false;
  }
  if (affineDimension(points) < 2) {
    error = "all points are collinear: no surface to smooth or mesh";
    return false;
  }
  Reconstruction reconstruction(points.begin(), points.end());
  const WallTimer smoothing_timer;
  reconstruction.increase_scale(kScaleSpaceIterations, Smoother(kJetNeighbours));
  addFigure(outcome, "time smoothing s", smoothing_timer.seconds());
  // A neighbourhood on one line gives a degenerate jet: never put such points on.
  for (auto point = reconstruction.points_begin(); point != reconstruction.points_end();
       ++point)
    if (!std::isfinite(point->x()) || !std::isfinite(point->y()) ||
        !std::isfinite(point->z())) {
      error = "the jet smoothing gave a non-finite point (a degenerate neighbourhood)";
      return false;
    }
  reconstruction.reconstruct_surface(Mesher());
  const std::vector<std::array<std::size_t, 3>> facets(reconstruction.facets_begin(),
                                                       reconstruction.facets_end());
  if (facets.empty()) {
    error = "the advancing front on the smoothed points gave no facet";
    return false;
  }
  if (!facetsOnInputPoints(facets, input_index, "scale space", outcome, error))
    return false;
  addFigure(outcome, "threads", std::size_t{1});
  addFigure(outcome, "smoothing iterations", kScaleSpaceIterations);
  addFigure(outcome, "jet neighbours", kJetNeighbours);
  addFigure(outcome, "distinct points", points.size());
  return true;
}

/** Median distance of a point to its nearest other point (zero distances, exact
 * duplicates, left out). */
double
medianNeighbourSpacing(const Cloud::ConstPtr& cloud,
                       pcl::search::KdTree<pcl::PointNormal>& tree,
                       const std::vector<int>& indices)
{
  std::vector<double> spacings;
  spacings.reserve(indices.size());
  pcl::Indices neighbours(2);
  std::vector<float> squared_distances(2);
  for (const int index : indices) {
    if (tree.nearestKSearch((*cloud)[index], 2, neighbours, squared_distances) < 2)
      continue;
    if (squared_distances[1] > 0.0f)
      spacings.push_back(std::sqrt(static_cast<double>(squared_distances[1])));
  }
  if (spacings.empty())
    return 0.0;
  auto middle = spacings.begin() + spacings.size() / 2;
  std::nth_element(spacings.begin(), middle, spacings.end());
  return *middle;
}

/** Estimates a normal at every finite point from its 16 nearest neighbours
 * (pcl::NormalEstimation); the orientation is arbitrary. Points where PCL gives none
 * (degenerate neighbourhoods) keep NaN. */
void
estimateNormals(const Cloud::Ptr& cloud,
                const pcl::search::KdTree<pcl::PointNormal>::Ptr& tree,
                const pcl::IndicesPtr& finite_indices)
{
  pcl::NormalEstimation<pcl::PointNormal, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setIndices(finite_indices);
  estimation.setSearchMethod(tree);
  estimation.setKSearch(kNormalNeighbours);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  for (auto& point : *cloud)
    point.normal_x = point.normal_y = point.normal_z =
        std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < finite_indices->size(); ++i) {
    pcl::PointNormal& point = (*cloud)[(*finite_indices)[i]];
    point.normal_x = normals[i].normal_x;
    point.normal_y = normals[i].normal_y;
    point.normal_z = normals[i].normal_z;
  }
}

/** Orients the normals consistently by propagation along a minimum spanning tree of
 * the symmetric k-nearest-neighbour graph, the edge weight 1 - |n_i . n_j| (Hoppe et
 * al. 1992, "Surface reconstruction from unorganized points", section 3.3): a normal
 * is flipped when it disagrees with its parent's. Each connected part of the graph
 * starts at its highest point, whose normal is turned to +z (outward for a closed
 * object). Points without a normal take no part. Returns the number of tree roots. */
std::size_t
orientNormalsAlongSpanningTree(Cloud& cloud,
                               pcl::search::KdTree<pcl::PointNormal>& tree)
{
  const std::size_t point_count = cloud.size();
  std::vector<int> oriented_points;
  for (std::size_t i = 0; i < point_count; ++i)
    if (isFinitePoint(cloud[i]) && hasFiniteNormal(cloud[i]))
      oriented_points.push_back(static_cast<int>(i));

  // Symmetric neighbour graph in compressed rows.
  std::vector<std::uint32_t> neighbour_table(oriented_points.size() *
                                             kNormalNeighbours);
  std::vector<std::uint32_t> neighbour_counts(oriented_points.size(), 0);
  std::vector<int> position_of_point(point_count, -1);
  for (std::size_t p = 0; p < oriented_points.size(); ++p)
    position_of_point[oriented_points[p]] = static_cast<int>(p);
  std::vector<std::uint32_t> degree(oriented_points.size(), 0);
  pcl::Indices neighbours;
  std::vector<float> squared_distances;
  for (std::size_t p = 0; p < oriented_points.size(); ++p) {
    tree.nearestKSearch(cloud[oriented_points[p]],
                        kNormalNeighbours + 1,
                        neighbours,
                        squared_distances);
    for (const int neighbour : neighbours) {
      const int q = position_of_point[neighbour];
      if (q < 0 || static_cast<std::size_t>(q) == p ||
          neighbour_counts[p] == static_cast<std::uint32_t>(kNormalNeighbours))
        continue;
      neighbour_table[p * kNormalNeighbours + neighbour_counts[p]++] =
          static_cast<std::uint32_t>(q);
      ++degree[p];
      ++degree[q];
    }
  }
  std::vector<std::size_t> row_start(oriented_points.size() + 1, 0);
  for (std::size_t p = 0; p < oriented_points.size(); ++p)
    row_start[p + 1] = row_start[p] + degree[p];
  std::vector<std::uint32_t> adjacency(row_start.back());
  std::vector<std::size_t> fill(row_start.begin(), row_start.end() - 1);
  for (std::size_t p = 0; p < oriented_points.size(); ++p)
    for (std::uint32_t k = 0; k < neighbour_counts[p]; ++k) {
      const std::uint32_t q = neighbour_table[p * kNormalNeighbours + k];
      adjacency[fill[p]++] = q;
      adjacency[fill[q]++] = static_cast<std::uint32_t>(p);
    }
  std::vector<std::uint32_t>().swap(neighbour_table);

  auto normalOf = [&](std::uint32_t p) -> Eigen::Vector3f {
    return cloud[oriented_points[p]].getNormalVector3fMap();
  };
  auto flip = [&](std::uint32_t p) {
    pcl::PointNormal& point = cloud[oriented_points[p]];
    point.normal_x = -point.normal_x;
    point.normal_y = -point.normal_y;
    point.normal_z = -point.normal_z;
  };

  // Roots in order of decreasing height: the first unvisited point of this order is
  // the highest point of its (wholly unvisited) part of the graph.
  std::vector<std::uint32_t> by_height(oriented_points.size());
  for (std::size_t p = 0; p < by_height.size(); ++p)
    by_height[p] = static_cast<std::uint32_t>(p);
  std::sort(by_height.begin(), by_height.end(), [&](std::uint32_t a, std::uint32_t b) {
    return cloud[oriented_points[a]].z > cloud[oriented_points[b]].z;
  });

  using QueueEntry =
      std::tuple<float, std::uint32_t, std::uint32_t>; // weight, to, from
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>>
      frontier;
  std::vector<char> visited(oriented_points.size(), 0);
  std::size_t roots = 0;
  auto pushEdges = [&](std::uint32_t p) {
    const Eigen::Vector3f normal = normalOf(p);
    for (std::size_t e = row_start[p]; e < row_start[p + 1]; ++e) {
      const std::uint32_t q = adjacency[e];
      if (!visited[q])
        frontier.emplace(1.0f - std::abs(normal.dot(normalOf(q))), q, p);
    }
  };
  for (const std::uint32_t root : by_height) {
    if (visited[root])
      continue;
    ++roots;
    visited[root] = 1;
    if (normalOf(root).z() < 0.0f)
      flip(root);
    pushEdges(root);
    while (!frontier.empty()) {
      const auto [weight, point, parent] = frontier.top();
      (void)weight;
      frontier.pop();
      if (visited[point])
        continue;
      visited[point] = 1;
      if (normalOf(point).dot(normalOf(parent)) < 0.0f)
        flip(point);
      pushEdges(point);
    }
  }
  return roots;
}

/** The cloud as gp3 and poisson get it: the file's normals, or estimated ones (and,
 * with \a orient, consistently oriented). \a usable_indices: finite points with a
 * finite normal. */
void
prepareNormals(const Cloud& cloud,
               bool has_normals,
               bool orient,
               Cloud::Ptr& prepared,
               pcl::search::KdTree<pcl::PointNormal>::Ptr& tree,
               pcl::IndicesPtr& usable_indices,
               MethodOutcome& outcome)
{
  prepared.reset(new Cloud(cloud));
  pcl::IndicesPtr finite_indices(new pcl::Indices);
  for (std::size_t i = 0; i < prepared->size(); ++i)
    if (isFinitePoint((*prepared)[i]))
      finite_indices->push_back(static_cast<int>(i));
  tree.reset(new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud(prepared, finite_indices);
  const WallTimer normal_timer;
  if (!has_normals) {
    estimateNormals(prepared, tree, finite_indices);
    if (orient)
      addFigure(outcome,
                "orientation trees",
                orientNormalsAlongSpanningTree(*prepared, *tree));
  }
  outcome.figures.emplace_back("normals", has_normals ? "from file" : "estimated");
  addFigure(outcome, "time normals s", normal_timer.seconds());
  usable_indices.reset(new pcl::Indices);
  for (const int index : *finite_indices)
    if (hasFiniteNormal((*prepared)[index]))
      usable_indices->push_back(index);
  addFigure(
      outcome, "points without normal", prepared->size() - usable_indices->size());
}

bool
runGreedyProjection(const Cloud& cloud,
                    bool has_normals,
                    MethodOutcome& outcome,
                    std::string& error)
{
  Cloud::Ptr prepared;
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree;
  pcl::IndicesPtr usable_indices;
  prepareNormals(cloud, has_normals, false, prepared, tree, usable_indices, outcome);
  const double spacing = medianNeighbourSpacing(prepared, *tree, *usable_indices);
  if (!(spacing > 0.0)) {
    error = "no two distinct points: the spacing is undefined";
    return false;
  }
  addFigure(outcome, "median spacing", spacing);
  addFigure(outcome, "search radius", kGreedySpacingMultiple * spacing);

  // GP3 on a compact cloud of the usable points (its polygon indices then need no
  // guessing about setIndices), mapped back to input indices afterwards.
  Cloud::Ptr usable(new Cloud);
  pcl::copyPointCloud(*prepared, *usable_indices, *usable);
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> greedy;
  greedy.setInputCloud(usable);
  greedy.setSearchRadius(kGreedySpacingMultiple * spacing);
  greedy.setMu(2.5);
  greedy.setMaximumNearestNeighbors(100);
  greedy.setMaximumSurfaceAngle(M_PI / 4.0); // 45 degrees
  greedy.setMinimumAngle(M_PI / 18.0);       // 10 degrees
  greedy.setMaximumAngle(2.0 * M_PI / 3.0);  // 120 degrees
  greedy.setNormalConsistency(false);
  greedy.reconstruct(outcome.polygons);
  for (pcl::Vertices& polygon : outcome.polygons)
    for (auto& vertex : polygon.vertices) {
      if (vertex < 0 || static_cast<std::size_t>(vertex) >= usable_indices->size()) {
        error = "greedy projection returned an index out of range";
        return false;
      }
      vertex = (*usable_indices)[vertex];
    }
  outcome.faces = outcome.polygons.size();
  addFigure(outcome, "threads", std::size_t{1});
  return true;
}

bool
runPoisson(const Cloud& cloud,
           bool has_normals,
           MethodOutcome& outcome,
           std::string& error)
{
  Cloud::Ptr prepared;
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree;
  pcl::IndicesPtr usable_indices;
  prepareNormals(cloud, has_normals, true, prepared, tree, usable_indices, outcome);
  if (usable_indices->empty()) {
    error = "no point with a normal";
    return false;
  }
  Cloud::Ptr oriented(new Cloud);
  pcl::copyPointCloud(*prepared, *usable_indices, *oriented);
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(kPoissonDepth);
  poisson.setInputCloud(oriented);
  poisson.reconstruct(outcome.mesh_vertices, outcome.polygons);
  if (outcome.polygons.empty()) {
    error = "Poisson produced no polygon";
    return false;
  }
  outcome.faces = outcome.polygons.size();
  addFigure(outcome, "threads", std::size_t{1});
  addFigure(outcome, "depth", static_cast<std::size_t>(kPoissonDepth));
  return true;
}

/** CGAL's alpha wrap of the finite points: watertight, 2-manifold and free of
 * self-intersections by construction, on new vertices at the offset from the points
 * (not interpolating). Alpha and offset follow the cloud's median nearest-neighbour
 * spacing rather than its bounding box (CGAL's examples: alpha = diagonal / 20 to
 * 1/300): the ball then rests on the sampling whatever the cloud's extent and density,
 * and the wrap's size follows the number of points. */
bool
runAlphaWrap(const Cloud::ConstPtr& cloud, MethodOutcome& outcome, std::string& error)
{
  // Duplicates merged: a point's nearest other point in the tree is then a distinct
  // one, also in a cloud whose every point is doubled.
  std::vector<Kernel::Point_3> points;
  std::vector<std::size_t> input_index;
  finitePointsInOrder(*cloud, true, points, input_index);
  const pcl::IndicesPtr distinct_indices(
      new pcl::Indices(input_index.begin(), input_index.end()));
  pcl::search::KdTree<pcl::PointNormal> tree;
  tree.setInputCloud(cloud, distinct_indices);
  const double spacing = medianNeighbourSpacing(cloud, tree, *distinct_indices);
  if (!(spacing > 0.0)) {
    error = "no two distinct points: the spacing is undefined";
    return false;
  }
  const double alpha = kWrapAlphaSpacingMultiple * spacing;
  const double offset = kWrapOffsetFraction * alpha;
  const Kernel::Iso_cuboid_3 box = CGAL::bounding_box(points.begin(), points.end());
  const double diagonal = std::sqrt(CGAL::squared_distance(box.min(), box.max()));

  CGAL::Surface_mesh<Kernel::Point_3> wrap;
  CGAL::alpha_wrap_3(points, alpha, offset, wrap);
  if (wrap.number_of_faces() == 0) {
    error = "the alpha wrap is empty";
    return false;
  }
  // The indices serve as positions below: no removed element may remain.
  if (wrap.has_garbage())
    wrap.collect_garbage();
  outcome.mesh_vertices.resize(wrap.number_of_vertices());
  for (const auto vertex : wrap.vertices()) {
    const Kernel::Point_3& position = wrap.point(vertex);
    pcl::PointNormal& mesh_vertex =
        outcome.mesh_vertices[static_cast<std::size_t>(vertex)];
    mesh_vertex.x = static_cast<float>(position.x());
    mesh_vertex.y = static_cast<float>(position.y());
    mesh_vertex.z = static_cast<float>(position.z());
  }
  outcome.polygons.reserve(wrap.number_of_faces());
  for (const auto face : wrap.faces()) {
    pcl::Vertices polygon;
    for (const auto vertex : wrap.vertices_around_face(wrap.halfedge(face)))
      polygon.vertices.push_back(static_cast<pcl::index_t>(vertex));
    outcome.polygons.push_back(std::move(polygon));
  }
  outcome.faces = outcome.polygons.size();
  addFigure(outcome, "threads", std::size_t{1});
  addFigure(outcome, "median spacing", spacing);
  addFigure(outcome, "alpha", alpha);
  addFigure(outcome, "offset", offset);
  addFigure(outcome, "diagonal over alpha", diagonal / alpha);
  addFigure(outcome, "wrap vertices", std::size_t{wrap.number_of_vertices()});
  return true;
}

/** Assembles the mesh: on the input points, or on the method's own vertices. */
void
assembleMesh(const Cloud& cloud, const MethodOutcome& outcome, pcl::PolygonMesh& mesh)
{
  if (outcome.mesh_vertices.empty()) {
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::copyPointCloud(cloud, vertices);
    pcl::toPCLPointCloud2(vertices, mesh.cloud);
  }
  else {
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::copyPointCloud(outcome.mesh_vertices, vertices);
    pcl::toPCLPointCloud2(vertices, mesh.cloud);
  }
  mesh.polygons = outcome.polygons;
}

int
runMethod(const std::string& method,
          const std::string& input_path,
          const std::string& output_path)
{
  Cloud::Ptr cloud(new Cloud);
  pcl_ufm::samples::PointFields fields;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(input_path, *cloud, fields, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl_ufm::samples::warnOutOfRangeValues(
      input_path, fields.out_of_range_values, "their points are left out");
  const bool has_normals = fields.normals;
  const double memory_after_load = peakMemoryMegabytes();

  MethodOutcome outcome;
  bool succeeded = false;
  const double cpu_start = processCpuSeconds();
  const WallTimer timer;
  if (method == "delaunay")
    succeeded = runDelaunay(*cloud, outcome, error);
  else if (method == "ufm")
    succeeded = runUmbrellaFacetMatching(*cloud, outcome, error);
  else if (method == "afsr")
    succeeded = runAdvancingFront(*cloud, outcome, error);
  else if (method == "gp3")
    succeeded = runGreedyProjection(*cloud, has_normals, outcome, error);
  else if (method == "poisson")
    succeeded = runPoisson(*cloud, has_normals, outcome, error);
  else if (method == "scale_space")
    succeeded = runScaleSpace(*cloud, outcome, error);
  else if (method == "alpha_wrap")
    succeeded = runAlphaWrap(cloud, outcome, error);
  const double seconds = timer.seconds();
  const double cpu_seconds = processCpuSeconds() - cpu_start;
  if (!succeeded) {
    std::fprintf(stderr,
                 "error: %s on %s: %s\n",
                 method.c_str(),
                 input_path.c_str(),
                 error.c_str());
    return 1;
  }
  const double memory_peak = peakMemoryMegabytes();

  double seconds_write = 0.0;
  if (outcome.writes_mesh) {
    const WallTimer write_timer;
    pcl::PolygonMesh mesh;
    assembleMesh(*cloud, outcome, mesh);
    if (!pcl_ufm::samples::saveMesh(output_path, mesh, error)) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return 1;
    }
    seconds_write = write_timer.seconds();
  }

  std::printf("method: %s\n", method.c_str());
  std::printf("points: %zu\n", cloud->size());
  std::printf("faces: %zu\n", outcome.faces);
  std::printf("seconds: %.4f\n", seconds);
  std::printf("cpu seconds: %.4f\n", cpu_seconds);
  std::printf("peak memory mb: %.1f\n", memory_peak);
  std::printf("peak memory after load mb: %.1f\n", memory_after_load);
  std::printf("input normals: %s\n", has_normals ? "yes" : "no");
  for (const auto& [key, value] : outcome.figures)
    std::printf("%s: %s\n", key.c_str(), value.c_str());
  std::printf("mesh: %s\n", outcome.writes_mesh ? output_path.c_str() : "none");
  std::printf("time write s: %.4f\n", seconds_write);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

} // namespace

int
main(int argc, char** argv)
{
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    printHelp(argv[0]);
    return 0;
  }
  if (argc != 4) {
    printHelp(argv[0]);
    return 1;
  }
  const std::string method = argv[1];
  if (!pcl_ufm::benchmark::isMethod(method)) {
    std::fprintf(stderr, "error: unknown method '%s' (see -h)\n", method.c_str());
    return 1;
  }
  try {
    return runMethod(method, argv[2], argv[3]);
  }
  catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: %s ran out of memory\n", method.c_str());
  }
  catch (const std::exception& exception) {
    std::fprintf(stderr, "error: %s threw: %s\n", method.c_str(), exception.what());
  }
  catch (...) {
    std::fprintf(stderr, "error: %s threw an unknown exception\n", method.c_str());
  }
  return 1;
}
