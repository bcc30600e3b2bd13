// SPDX-License-Identifier: GPL-3.0-or-later
// Fidelity figures: area-sampled distances from a mesh to its truth and to its input
// points (CGAL's AABB tree for the triangles, our k-d tree for the points), and the
// webs (long edges with no short detour over the rest of the surface).
#include "matching/nearest_neighbours.h"
#include "support/disjoint_sets.h"

#include <pcl_ufm/mesh_fidelity.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>

namespace pcl_ufm {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using TriangleSoup = std::vector<Triangle3>;
using SoupPrimitive =
    CGAL::AABB_triangle_primitive<Kernel, TriangleSoup::const_iterator>;
using SoupTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SoupPrimitive>>;
using Edge = std::array<std::uint32_t, 2>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int
resolveThreads(unsigned int requested)
{
  if (requested > 0)
    return static_cast<int>(requested);
  const unsigned int hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

const double*
vertexOf(const std::vector<double>& xyz, std::uint32_t v)
{
  return &xyz[3 * static_cast<std::size_t>(v)];
}

double
distanceBetween(const double* p, const double* q)
{
  const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/** The median of \a values (the mean of the middle two for an even count); reorders
 * them. */
double
median(double* values, std::size_t count)
{
  const std::size_t middle = count / 2;
  std::nth_element(values, values + middle, values + count);
  if (count % 2 == 1)
    return values[middle];
  const double below = *std::max_element(values, values + middle);
  return 0.5 * (below + values[middle]);
}

/** SplitMix64's finalizer: a well-mixed 64-bit hash. */
std::uint64_t
mix64(std::uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/** SplitMix64 (Steele, Lea and Flood 2014), one stream per face started from a hash of
 * the seed and the face: the same samples on every platform (std's distributions are
 * not specified bit for bit) and for any number of threads. */
struct SampleStream {
  std::uint64_t state;

  double
  unit()
  {
    state += 0x9E3779B97F4A7C15ull;
    return static_cast<double>(mix64(state) >> 11) * 0x1.0p-53;
  }
};

/** What a face offers the figures. */
enum class FaceUse : unsigned char {
  unusable,  ///< a corner out of range, repeated, or not finite: no geometry at all
  zero_area, ///< usable corners with no area: has edges, takes no samples
  measured   ///< sampled, and a target of the distances
};

FaceUse
classifyFace(const std::vector<double>& xyz, const Triangle& face, double& area)
{
  area = 0.0;
  const std::size_t vertex_count = xyz.size() / 3;
  if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2])
    return FaceUse::unusable;
  for (const std::uint32_t v : face) {
    if (v >= vertex_count)
      return FaceUse::unusable;
    const double* p = vertexOf(xyz, v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return FaceUse::unusable;
  }
  const double* a = vertexOf(xyz, face[0]);
  const double* b = vertexOf(xyz, face[1]);
  const double* c = vertexOf(xyz, face[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {
      u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!std::isfinite(area))
    return FaceUse::unusable; // coordinates so large that the area overflows
  return area > 0.0 ? FaceUse::measured : FaceUse::zero_area;
}

/** The distinct undirected edges of the faces \a face_indices, ascending. */
std::vector<Edge>
uniqueEdges(const std::vector<Triangle>& faces,
            const std::vector<std::uint32_t>& face_indices)
{
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * face_indices.size());
  for (const std::uint32_t f : face_indices)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = faces[f][k], b = faces[f][(k + 1) % 3];
      keys.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Edge> edges(keys.size());
  for (std::size_t e = 0; e < keys.size(); ++e)
    edges[e] = {static_cast<std::uint32_t>(keys[e] >> 32),
                static_cast<std::uint32_t>(keys[e])};
  return edges;
}

/** A mesh as the distances see it: its measured faces, how many samples each takes,
 * and which corners and edges each measures for the maxima. */
struct MeasuredSurface {
  std::vector<std::uint32_t> faces;        ///< indices of the measured faces
  std::vector<double> areas;               ///< per measured face
  std::vector<std::size_t> sample_offsets; ///< per measured face, then the total
  /// Per measured face: bit k, corner k is first met here; bit 3 + k, the edge from
  /// corner k to the next. Each corner and edge is measured once, in that face.
  std::vector<unsigned char> first_met;
  double area = 0.0;
  double diagonal = 0.0; ///< of the bounding box of the measured faces' corners
  std::size_t unmeasured_faces = 0;
};

MeasuredSurface
measuredSurface(const std::vector<double>& xyz,
                const std::vector<Triangle>& faces,
                std::size_t samples)
{
  MeasuredSurface surface;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    double area = 0.0;
    if (classifyFace(xyz, faces[f], area) != FaceUse::measured) {
      ++surface.unmeasured_faces;
      continue;
    }
    surface.faces.push_back(static_cast<std::uint32_t>(f));
    surface.areas.push_back(area);
    surface.area += area;
  }
  // Each face its share of the samples by area, rounded up: a face far smaller than
  // the average still has one.
  surface.sample_offsets.resize(surface.faces.size() + 1, 0);
  for (std::size_t i = 0; i < surface.faces.size(); ++i) {
    const double share = std::ceil(double(samples) * (surface.areas[i] / surface.area));
    surface.sample_offsets[i + 1] =
        surface.sample_offsets[i] + std::max<std::size_t>(1, std::size_t(share));
  }

  const std::vector<Edge> edges = uniqueEdges(faces, surface.faces);
  std::vector<char> vertex_met(xyz.size() / 3, 0), edge_met(edges.size(), 0);
  surface.first_met.assign(surface.faces.size(), 0);
  double low[3] = {kInfinity, kInfinity, kInfinity};
  double high[3] = {-kInfinity, -kInfinity, -kInfinity};
  for (std::size_t i = 0; i < surface.faces.size(); ++i) {
    const Triangle& face = faces[surface.faces[i]];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % 3];
      if (!vertex_met[a]) {
        vertex_met[a] = 1;
        surface.first_met[i] |= 1 << k;
        for (int axis = 0; axis < 3; ++axis) {
          low[axis] = std::min(low[axis], vertexOf(xyz, a)[axis]);
          high[axis] = std::max(high[axis], vertexOf(xyz, a)[axis]);
        }
      }
      const Edge edge = {std::min(a, b), std::max(a, b)};
      const std::size_t e =
          std::lower_bound(edges.begin(), edges.end(), edge) - edges.begin();
      if (!edge_met[e]) {
        edge_met[e] = 1;
        surface.first_met[i] |= 8 << k;
      }
    }
  }
  if (!surface.faces.empty())
    surface.diagonal = distanceBetween(low, high);
  return surface;
}

/** Distance summaries of one surface to a target, in the units of the coordinates. */
struct DistanceFigures {
  double max = 0.0;
  std::array<double, 3> max_at = {kNaN, kNaN, kNaN}; ///< where max is met
  double p999 = 0.0;      ///< 99.9% of the area is at most this far
  double mean = 0.0;      ///< by area
  double far_share = 0.0; ///< of the area, farther than the threshold
};

/** Distances from \a surface (over \a xyz and \a faces) to whatever \a distance_to
 * measures: a copy per thread, which may keep scratch space and, between the queries
 * of one face (its centroid, then its samples), what the last one found. \a seed
 * chooses the samples' streams. */
template <typename DistanceTo>
DistanceFigures
measureDistances(const std::vector<double>& xyz,
                 const std::vector<Triangle>& faces,
                 const MeasuredSurface& surface,
                 const DistanceTo& distance_to,
                 double far_distance,
                 std::uint64_t seed,
                 int threads)
{
  const std::size_t face_count = surface.faces.size();
  std::vector<double> sample_distances(surface.sample_offsets.back());
  // Per measured face: the largest distance met at it and where; the largest over the
  // faces (the lowest face on a tie) is then the same on any number of threads.
  std::vector<double> face_largest(face_count, 0.0);
  std::vector<std::array<double, 3>> face_largest_at(face_count);
  int failures = 0;
#pragma omp parallel num_threads(threads)
  {
    DistanceTo local_distance_to = distance_to;
    try {
#pragma omp for schedule(dynamic, 256) nowait
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(face_count); ++i) {
        const Triangle& face = faces[surface.faces[i]];
        const double* a = vertexOf(xyz, face[0]);
        const double* b = vertexOf(xyz, face[1]);
        const double* c = vertexOf(xyz, face[2]);
        // The maximum also at every centroid, corner and edge midpoint: a sliver far
        // off is measured at its middle and its tips.
        double centroid[3];
        for (int k = 0; k < 3; ++k)
          centroid[k] = (a[k] + b[k] + c[k]) / 3.0;
        double largest = -1.0;
        std::array<double, 3>& largest_at = face_largest_at[i];
        const auto meet = [&](double d, const double* p) {
          if (d > largest) {
            largest = d;
            largest_at = {p[0], p[1], p[2]};
          }
        };
        meet(local_distance_to.startingAt(centroid), centroid);
        SampleStream stream{mix64(seed ^ mix64(surface.faces[i]))};
        for (std::size_t s = surface.sample_offsets[i];
             s < surface.sample_offsets[i + 1];
             ++s) {
          // Uniform on the parallelogram, folded onto the triangle.
          double u = stream.unit(), w = stream.unit();
          if (u + w > 1.0) {
            u = 1.0 - u;
            w = 1.0 - w;
          }
          double p[3];
          for (int k = 0; k < 3; ++k)
            p[k] = a[k] + u * (b[k] - a[k]) + w * (c[k] - a[k]);
          sample_distances[s] = local_distance_to.near(p);
          meet(sample_distances[s], p);
        }
        const double* corners[3] = {a, b, c};
        for (int k = 0; k < 3; ++k) {
          if (surface.first_met[i] & (1 << k))
            meet(local_distance_to.near(corners[k]), corners[k]);
          if (surface.first_met[i] & (8 << k)) {
            const double* p = corners[k];
            const double* q = corners[(k + 1) % 3];
            const double midpoint[3] = {
                0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
            meet(local_distance_to.near(midpoint), midpoint);
          }
        }
        face_largest[i] = largest;
      }
    }
    catch (const std::exception&) {
      // An exception may not leave the parallel region (nowait: no barrier skipped).
#pragma omp atomic
      ++failures;
    }
  }
  if (failures > 0)
    throw std::runtime_error("a distance query failed");

  // Each sample stands for its face's area over its face's samples; summed in sample
  // order, so the figures do not depend on the threads.
  std::vector<std::pair<double, double>> weighted(sample_distances.size());
  double weight_sum = 0.0, weighted_distance_sum = 0.0, far_weight = 0.0;
  for (std::size_t i = 0; i < face_count; ++i) {
    const std::size_t begin = surface.sample_offsets[i],
                      end = surface.sample_offsets[i + 1];
    const double weight = surface.areas[i] / static_cast<double>(end - begin);
    for (std::size_t s = begin; s < end; ++s) {
      weighted[s] = {sample_distances[s], weight};
      weight_sum += weight;
      weighted_distance_sum += weight * sample_distances[s];
      if (sample_distances[s] > far_distance)
        far_weight += weight;
    }
  }
  std::sort(weighted.begin(), weighted.end());
  DistanceFigures figures;
  for (std::size_t i = 0; i < face_count; ++i)
    if (face_largest[i] > figures.max || i == 0) {
      figures.max = face_largest[i];
      figures.max_at = face_largest_at[i];
    }
  figures.mean = weighted_distance_sum / weight_sum;
  figures.far_share = far_weight / weight_sum;
  double below = 0.0;
  for (const auto& sample : weighted) {
    below += sample.second;
    figures.p999 = sample.first;
    if (below >= 0.999 * weight_sum)
      break;
  }
  return figures;
}

/** Distance to a triangle soup through CGAL's AABB tree (its queries are const).
 * near() starts from the closest point of the query before: the samples of one face
 * then skip most of the tree's own search for a start (a k-d tree of the triangles'
 * reference points), and the first candidate is already close. */
struct DistanceToTriangles {
  const SoupTree* tree;
  SoupTree::Point_and_primitive_id last{};

  double
  startingAt(const double* p)
  {
    const Point3 query(p[0], p[1], p[2]);
    last = tree->closest_point_and_primitive(query);
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(query, last.first)));
  }
  double
  near(const double* p)
  {
    const Point3 query(p[0], p[1], p[2]);
    last = tree->closest_point_and_primitive(query, last);
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(query, last.first)));
  }
};

/** Distance to the nearest input point; the scratch arrays are this copy's. */
struct DistanceToPoints {
  const NearestNeighbours* tree;
  std::vector<std::uint32_t> indices;
  std::vector<float> squared_distances;

  double
  startingAt(const double* p)
  {
    const float query[3] = {float(p[0]), float(p[1]), float(p[2])};
    tree->nearest(query, 1, indices, squared_distances);
    return std::sqrt(double(squared_distances[0]));
  }
  double
  near(const double* p)
  {
    return startingAt(p);
  }
};

/** The measured faces of a surface as a CGAL triangle soup. */
TriangleSoup
soupOf(const std::vector<double>& xyz,
       const std::vector<Triangle>& faces,
       const MeasuredSurface& surface)
{
  auto point = [&](std::uint32_t v) {
    const double* p = vertexOf(xyz, v);
    return Point3(p[0], p[1], p[2]);
  };
  TriangleSoup soup;
  soup.reserve(surface.faces.size());
  for (const std::uint32_t f : surface.faces)
    soup.emplace_back(point(faces[f][0]), point(faces[f][1]), point(faces[f][2]));
  return soup;
}

/** Per input point (finite points only, renumbered), the distance to its nearest
 * other point and its local spacing. */
struct PointSpacings {
  std::vector<double> nearest_other;
  std::vector<double> local;
};

PointSpacings
spacingsOf(const NearestNeighbours& tree, std::size_t neighbours, int threads)
{
  const std::size_t count = tree.size();
  PointSpacings spacings;
  spacings.nearest_other.assign(count, 0.0);
  spacings.local.assign(count, 0.0);
  const int wanted = static_cast<int>(neighbours + 1); // the point itself comes too
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::uint32_t> indices;
    std::vector<float> squared_distances;
    std::vector<double> others;
    others.reserve(neighbours + 1);
    // In the tree's leaf order: each query finds its neighbours in memory just read.
#pragma omp for schedule(static, 4096)
    for (std::int64_t slot = 0; slot < static_cast<std::int64_t>(count); ++slot) {
      const std::uint32_t point = tree.pointInLeafOrder(slot);
      tree.nearest(
          tree.coordinatesInLeafOrder(slot), wanted, indices, squared_distances);
      others.clear();
      for (std::size_t k = 0; k < indices.size() && others.size() < neighbours; ++k)
        if (indices[k] != point)
          others.push_back(std::sqrt(double(squared_distances[k])));
      spacings.nearest_other[point] = others.front();
      spacings.local[point] = median(others.data(), others.size());
    }
  }
  return spacings;
}

/** Web edges: per long edge, whether a path of edges that are not long joins its ends
 * within the detour bound. */
class WebSearch {
 public:
  WebSearch(const std::vector<double>& xyz,
            const std::vector<Edge>& edges,
            const std::vector<double>& lengths,
            const std::vector<char>& is_long)
  : xyz_(xyz)
  {
    // The fine edges as a compressed adjacency, both directions.
    const std::size_t vertex_count = xyz.size() / 3;
    offsets_.assign(vertex_count + 1, 0);
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (!is_long[e]) {
        ++offsets_[edges[e][0] + 1];
        ++offsets_[edges[e][1] + 1];
      }
    for (std::size_t v = 0; v < vertex_count; ++v)
      offsets_[v + 1] += offsets_[v];
    neighbours_.resize(offsets_.back());
    lengths_.resize(offsets_.back());
    std::vector<std::size_t> next(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (!is_long[e])
        for (int end = 0; end < 2; ++end) {
          const std::size_t at = next[edges[e][end]]++;
          neighbours_[at] = edges[e][1 - end];
          lengths_[at] = lengths[e];
        }
    // Ends in different pieces of the fine edges (a stray point, a separate part) need
    // no search: a sail to a point far off would otherwise sweep the whole surface.
    DisjointSets pieces(vertex_count);
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (!is_long[e])
        pieces.join(edges[e][0], edges[e][1]);
    piece_.resize(vertex_count);
    for (std::size_t v = 0; v < vertex_count; ++v)
      piece_[v] = pieces.find(static_cast<std::uint32_t>(v));
  }

  /** Per-thread state of the searches, reset after each. */
  struct Scratch {
    std::vector<double> path_length; ///< best known from the source; infinity: unseen
    std::vector<std::uint32_t> reached;
    /// (lower bound on a path through the vertex, vertex), a heap
    std::vector<std::pair<double, std::uint32_t>> queue;
  };

  Scratch
  scratch() const
  {
    return Scratch{std::vector<double>(xyz_.size() / 3, kInfinity), {}, {}};
  }

  /** Whether a fine path from \a source to \a target is at most \a bound long: A*
   * with the straight-line distance to the target (a lower bound on the rest of any
   * path), so that only vertices that could lie on such a path are visited. */
  bool
  joinedWithin(std::uint32_t source,
               std::uint32_t target,
               double bound,
               Scratch& scratch) const
  {
    if (piece_[source] != piece_[target])
      return false;
    const double* goal = vertexOf(xyz_, target);
    auto later = [](const std::pair<double, std::uint32_t>& x,
                    const std::pair<double, std::uint32_t>& y) { return x > y; };
    auto visit = [&](std::uint32_t v, double length) {
      const double estimate = length + distanceBetween(vertexOf(xyz_, v), goal);
      if (!(estimate <= bound) || !(length < scratch.path_length[v]))
        return;
      if (scratch.path_length[v] == kInfinity)
        scratch.reached.push_back(v);
      scratch.path_length[v] = length;
      scratch.queue.emplace_back(estimate, v);
      std::push_heap(scratch.queue.begin(), scratch.queue.end(), later);
    };
    visit(source, 0.0);
    bool joined = false;
    while (!scratch.queue.empty() && !joined) {
      std::pop_heap(scratch.queue.begin(), scratch.queue.end(), later);
      const std::uint32_t v = scratch.queue.back().second;
      const double estimate = scratch.queue.back().first;
      scratch.queue.pop_back();
      const double length = scratch.path_length[v];
      if (estimate > length + distanceBetween(vertexOf(xyz_, v), goal))
        continue; // a shorter way to v was queued after this one
      joined = v == target;
      for (std::size_t k = offsets_[v]; k < offsets_[v + 1] && !joined; ++k)
        visit(neighbours_[k], length + lengths_[k]);
    }
    for (const std::uint32_t v : scratch.reached)
      scratch.path_length[v] = kInfinity;
    scratch.reached.clear();
    scratch.queue.clear();
    return joined;
  }

 private:
  const std::vector<double>& xyz_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> neighbours_;
  std::vector<double> lengths_;
  std::vector<std::uint32_t> piece_; ///< per vertex, its piece's smallest vertex
};

/** Median spacing, the distances to the points, the longest edge and the webs. */
void
computePointFigures(const std::vector<double>& xyz,
                    const std::vector<Triangle>& faces,
                    const MeasuredSurface& surface,
                    const std::vector<double>& input_xyz,
                    const MeshFidelityParameters& parameters,
                    int threads,
                    MeshFidelity& fidelity)
{
  std::vector<float> points;
  points.reserve(input_xyz.size());
  for (std::size_t i = 0; i + 2 < input_xyz.size(); i += 3) {
    const float p[3] = {
        float(input_xyz[i]), float(input_xyz[i + 1]), float(input_xyz[i + 2])};
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
      points.insert(points.end(), p, p + 3);
  }
  if (points.size() < 6)
    return; // no two points: no spacing
  const NearestNeighbours tree(std::move(points), static_cast<unsigned int>(threads));
  const PointSpacings spacings = spacingsOf(
      tree, std::max<std::size_t>(1, parameters.spacing_neighbours), threads);
  std::vector<double> nearest_other = spacings.nearest_other;
  const double spacing = median(nearest_other.data(), nearest_other.size());
  if (!(spacing > 0.0)) {
    fidelity.failure_message =
        "median spacing is 0 (most points duplicated): no spacing or web figure";
    return;
  }
  fidelity.median_spacing = spacing;

  if (!surface.faces.empty()) {
    const DistanceFigures to_points =
        measureDistances(xyz,
                         faces,
                         surface,
                         DistanceToPoints{&tree, {}, {}},
                         parameters.points_far_spacings * spacing,
                         parameters.seed,
                         threads);
    fidelity.points_distance_max_spacings = to_points.max / spacing;
    fidelity.points_distance_p999_spacings = to_points.p999 / spacing;
    fidelity.points_far_area_share = to_points.far_share;
  }

  // Edges of every face with usable corners (zero-area ones too: a flat sliver can be
  // a web as well).
  std::vector<std::uint32_t> usable_faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    double area = 0.0;
    if (classifyFace(xyz, faces[f], area) != FaceUse::unusable)
      usable_faces.push_back(static_cast<std::uint32_t>(f));
  }
  if (usable_faces.empty())
    return;
  const std::vector<Edge> edges = uniqueEdges(faces, usable_faces);

  // A vertex's spacing is its nearest input point's: its own where it is one.
  const std::size_t vertex_count = xyz.size() / 3;
  std::vector<double> vertex_spacing(vertex_count, 0.0);
  std::vector<char> on_edge(vertex_count, 0);
  for (const Edge& edge : edges)
    on_edge[edge[0]] = on_edge[edge[1]] = 1;
#pragma omp parallel num_threads(threads)
  {
    DistanceToPoints nearest{&tree, {}, {}};
#pragma omp for schedule(static, 4096)
    for (std::int64_t v = 0; v < static_cast<std::int64_t>(vertex_count); ++v)
      if (on_edge[v]) {
        nearest.startingAt(vertexOf(xyz, static_cast<std::uint32_t>(v)));
        vertex_spacing[v] = spacings.local[nearest.indices[0]];
      }
  }

  std::vector<double> lengths(edges.size());
  std::vector<char> is_long(edges.size(), 0);
  std::vector<std::size_t> long_edges;
  double longest = 0.0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const std::uint32_t a = edges[e][0], b = edges[e][1];
    lengths[e] = distanceBetween(vertexOf(xyz, a), vertexOf(xyz, b));
    longest = std::max(longest, lengths[e]);
    is_long[e] = lengths[e] > parameters.long_edge_factor *
                                  std::min(vertex_spacing[a], vertex_spacing[b]);
    if (is_long[e])
      long_edges.push_back(e);
  }
  fidelity.longest_edge_spacings = longest / spacing;
  fidelity.long_edges = long_edges.size();

  // A lid over an unscanned opening has long edges whose ends are joined along the
  // opening's rim within about pi/2 of the chord; a web between parts near in space
  // but far apart along the surface (a hand and the head), or a sail to a stray
  // point, has no such short detour.
  const WebSearch search(xyz, edges, lengths, is_long);
  std::vector<char> is_web(edges.size(), 0);
#pragma omp parallel num_threads(threads)
  {
    WebSearch::Scratch scratch = search.scratch();
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(long_edges.size()); ++i) {
      const std::size_t e = long_edges[i];
      is_web[e] = !search.joinedWithin(
          edges[e][0], edges[e][1], parameters.web_detour_factor * lengths[e], scratch);
    }
  }

  double longest_web = 0.0;
  for (const std::size_t e : long_edges)
    if (is_web[e]) {
      fidelity.web_edge_vertices.push_back(edges[e]);
      longest_web = std::max(longest_web, lengths[e]);
    }
  fidelity.web_edges = fidelity.web_edge_vertices.size();
  fidelity.longest_web_edge_spacings = longest_web / spacing;
  if (fidelity.web_edges == 0)
    return;
  for (const std::uint32_t f : usable_faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = faces[f][k], b = faces[f][(k + 1) % 3];
      const Edge edge = {std::min(a, b), std::max(a, b)};
      if (std::binary_search(fidelity.web_edge_vertices.begin(),
                             fidelity.web_edge_vertices.end(),
                             edge)) {
        fidelity.web_faces.push_back(f);
        break;
      }
    }
  fidelity.web_triangles = fidelity.web_faces.size();
}

/** The distances both ways between the mesh and the truth, in truth diagonals. */
void
computeTruthFigures(const std::vector<double>& xyz,
                    const std::vector<Triangle>& faces,
                    const MeasuredSurface& surface,
                    const std::vector<double>& truth_xyz,
                    const std::vector<Triangle>& truth_faces,
                    const MeshFidelityParameters& parameters,
                    int threads,
                    MeshFidelity& fidelity)
{
  const MeasuredSurface truth =
      measuredSurface(truth_xyz, truth_faces, parameters.surface_samples);
  fidelity.unmeasured_truth_faces = truth.unmeasured_faces;
  if (truth.faces.empty())
    return;
  fidelity.has_truth = true;
  fidelity.truth_samples = truth.sample_offsets.back();
  const double diagonal = truth.diagonal;
  fidelity.truth_diagonal = diagonal;
  if (surface.faces.empty())
    return;

  const TriangleSoup truth_soup = soupOf(truth_xyz, truth_faces, truth);
  SoupTree truth_tree(truth_soup.begin(), truth_soup.end());
  truth_tree.build(); // both built before the threads query them
  truth_tree.accelerate_distance_queries();
  const DistanceFigures to_truth =
      measureDistances(xyz,
                       faces,
                       surface,
                       DistanceToTriangles{&truth_tree},
                       parameters.truth_far_fraction * diagonal,
                       parameters.seed,
                       threads);
  fidelity.truth_distance_max = to_truth.max / diagonal;
  fidelity.truth_distance_max_at = to_truth.max_at;
  fidelity.truth_distance_p999 = to_truth.p999 / diagonal;
  fidelity.truth_distance_mean = to_truth.mean / diagonal;
  fidelity.truth_far_area_share = to_truth.far_share;

  const TriangleSoup mesh_soup = soupOf(xyz, faces, surface);
  SoupTree mesh_tree(mesh_soup.begin(), mesh_soup.end());
  mesh_tree.build();
  mesh_tree.accelerate_distance_queries();
  // Other streams than the mesh's, so that a truth equal to the mesh is not sampled
  // at the very same points.
  const DistanceFigures to_mesh = measureDistances(truth_xyz,
                                                   truth_faces,
                                                   truth,
                                                   DistanceToTriangles{&mesh_tree},
                                                   kInfinity,
                                                   mix64(parameters.seed + 1),
                                                   threads);
  fidelity.truth_to_mesh_distance_max = to_mesh.max / diagonal;
  fidelity.truth_to_mesh_distance_mean = to_mesh.mean / diagonal;
}

MeshFidelity
computeFidelity(const std::vector<double>& vertex_xyz,
                const std::vector<Triangle>& faces,
                const std::vector<double>& input_xyz,
                const std::vector<double>* truth_xyz,
                const std::vector<Triangle>* truth_faces,
                const MeshFidelityParameters& parameters)
{
  MeshFidelity fidelity;
  try {
    const int threads = resolveThreads(parameters.number_of_threads);
    const MeasuredSurface surface =
        measuredSurface(vertex_xyz, faces, parameters.surface_samples);
    fidelity.unmeasured_faces = surface.unmeasured_faces;
    fidelity.mesh_samples = surface.sample_offsets.back();
    if (truth_xyz)
      computeTruthFigures(vertex_xyz,
                          faces,
                          surface,
                          *truth_xyz,
                          *truth_faces,
                          parameters,
                          threads,
                          fidelity);
    computePointFigures(
        vertex_xyz, faces, surface, input_xyz, parameters, threads, fidelity);
  }
  catch (const std::exception& exception) {
    fidelity.failure_message =
        std::string("fidelity figures incomplete: ") + exception.what();
  }
  return fidelity;
}

} // namespace

MeshFidelity
computeMeshFidelity(const std::vector<double>& vertex_xyz,
                    const std::vector<Triangle>& faces,
                    const std::vector<double>& input_xyz,
                    const MeshFidelityParameters& parameters)
{
  return computeFidelity(vertex_xyz, faces, input_xyz, nullptr, nullptr, parameters);
}

MeshFidelity
computeMeshFidelity(const std::vector<double>& vertex_xyz,
                    const std::vector<Triangle>& faces,
                    const std::vector<double>& input_xyz,
                    const std::vector<double>& truth_xyz,
                    const std::vector<Triangle>& truth_faces,
                    const MeshFidelityParameters& parameters)
{
  return computeFidelity(
      vertex_xyz, faces, input_xyz, &truth_xyz, &truth_faces, parameters);
}

} // namespace pcl_ufm
