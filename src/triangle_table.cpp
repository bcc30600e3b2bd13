// SPDX-License-Identifier: GPL-3.0-or-later
#include "triangle_table.h"

#include "delaunay_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl_ufm {

float
circumcircleDiameter(const double* p, const double* q, const double* r)
{
  const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  const double w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const double d[3] = {r[0] - q[0], r[1] - q[1], r[2] - q[2]};
  const double cross[3] = {u[1] * w[2] - u[2] * w[1],
                           u[2] * w[0] - u[0] * w[2],
                           u[0] * w[1] - u[1] * w[0]};
  const double twice_area = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] +
                                      cross[2] * cross[2]);
  const double lengths = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
                                   (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) *
                                   (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  if (!(twice_area > 0.0))
    return std::numeric_limits<float>::infinity();
  // R = |u| |w| |d| / (4 area) = lengths / (2 twice_area); diameter = 2R.
  return static_cast<float>(lengths / twice_area);
}

double
longestEdgeSquared(const TriangleTable& table, const std::vector<double>& xyz, std::size_t t)
{
  const std::uint32_t* c = &table.corners[3 * t];
  double longest = 0.0;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t u = c[k], v = c[(k + 1) % 3];
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double delta = xyz[3 * u + axis] - xyz[3 * v + axis];
      squared += delta * delta;
    }
    longest = std::max(longest, squared);
  }
  return longest;
}

double
medianLongestEdge(const TriangleTable& table,
                  const std::vector<double>& xyz,
                  const std::vector<std::uint8_t>& in_mesh)
{
  return std::sqrt(
      medianLongestEdgeSquared(table, xyz, [&in_mesh](std::size_t t) { return in_mesh[t] != 0; }));
}

void
buildTriangleTable(DelaunayFaces& faces,
                   const std::vector<double>& xyz,
                   TriangleTable& table,
                   unsigned int threads)
{
  if (threads == 0)
    threads = 1;
  table = TriangleTable();
  const std::uint32_t n = static_cast<std::uint32_t>(xyz.size() / 3);
  const std::size_t triangle_count = faces.gabriel.size();
  table.vertex_count = n;

  // Canonical numbering: bucket by lowest corner (counting sort), then order each
  // bucket by the other two corners.
  LargeArray<std::uint32_t> order(triangle_count);
  {
    std::vector<std::uint32_t> bucket_start(n + 1, 0);
    for (std::size_t t = 0; t < triangle_count; ++t)
      ++bucket_start[faces.corners[3 * t] + 1];
    std::partial_sum(bucket_start.begin(), bucket_start.end(), bucket_start.begin());
    std::vector<std::uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (std::size_t t = 0; t < triangle_count; ++t)
      order[fill[faces.corners[3 * t]]++] = static_cast<std::uint32_t>(t);
    const auto& c = faces.corners;
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
    for (std::int64_t vertex = 0; vertex < static_cast<std::int64_t>(n); ++vertex) {
      const auto v = static_cast<std::uint32_t>(vertex);
      std::sort(order.begin() + bucket_start[v],
                order.begin() + bucket_start[v + 1],
                [&c](std::uint32_t a, std::uint32_t b) {
                  return c[3 * a + 1] != c[3 * b + 1] ? c[3 * a + 1] < c[3 * b + 1]
                                                      : c[3 * a + 2] < c[3 * b + 2];
                });
    }
  }
  table.corners.resize(3 * triangle_count);
  table.gabriel.resize(triangle_count);
  table.size.resize(triangle_count);
  const bool with_opposite = faces.opposite.size() == 2 * triangle_count;
  if (with_opposite)
    table.opposite.resize(2 * triangle_count);
#pragma omp parallel for schedule(static, 8192) num_threads(threads)
  for (std::int64_t t = 0; t < static_cast<std::int64_t>(triangle_count); ++t) {
    const std::uint32_t source = order[t];
    for (int k = 0; k < 3; ++k)
      table.corners[3 * t + k] = faces.corners[3 * source + k];
    table.gabriel[t] = faces.gabriel[source];
    if (with_opposite) {
      // Lower vertex first (the infinite one last): the triangulation's own order of a
      // face's two sides depends on its memory layout, which must not show.
      const std::uint32_t a = faces.opposite[2 * source], b = faces.opposite[2 * source + 1];
      table.opposite[2 * t] = std::min(a, b);
      table.opposite[2 * t + 1] = std::max(a, b);
    }
  }
  faces = DelaunayFaces();
  order.clear();
  order.shrink_to_fit();

#pragma omp parallel for schedule(static, 8192) num_threads(threads)
  for (std::int64_t t = 0; t < static_cast<std::int64_t>(triangle_count); ++t) {
    const std::uint32_t* c = &table.corners[3 * t];
    table.size[t] = circumcircleDiameter(&xyz[3 * c[0]], &xyz[3 * c[1]], &xyz[3 * c[2]]);
  }

  // Vertex lists: visiting triangles in number order keeps each list ascending.
  table.vertex_offsets.assign(n + 1, 0);
  for (const std::uint32_t v : table.corners)
    ++table.vertex_offsets[v + 1];
  std::partial_sum(table.vertex_offsets.begin(),
                   table.vertex_offsets.end(),
                   table.vertex_offsets.begin());
  table.vertex_triangles.resize(3 * triangle_count);
  table.triangle_slots.resize(3 * triangle_count);
  {
    std::vector<std::uint32_t> fill(table.vertex_offsets.begin(),
                                    table.vertex_offsets.end() - 1);
    for (std::size_t t = 0; t < triangle_count; ++t)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t slot = fill[table.corners[3 * t + k]]++;
        table.vertex_triangles[slot] = static_cast<std::uint32_t>(t);
        table.triangle_slots[3 * t + k] = slot;
      }
  }

  // Edges: each side (a, b) with a < b is bucketed at a; sorting a bucket by
  // (b, triangle) groups the triangles of one edge, in ascending triangle order.
  // 8 bytes: this array (3 per triangle) is the largest of the whole reconstruction's
  // peak, which is here.
  struct Side {
    std::uint32_t upper;
    std::uint32_t triangle_side; // 3 t + side, side 0, 1, 2 as in triangle_edges
  };
  std::vector<std::uint32_t> side_start(n + 1, 0);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    side_start[table.corners[3 * t] + 1] += 2;
    side_start[table.corners[3 * t + 1] + 1] += 1;
  }
  std::partial_sum(side_start.begin(), side_start.end(), side_start.begin());
  LargeArray<Side> sides(3 * triangle_count);
  {
    std::vector<std::uint32_t> fill(side_start.begin(), side_start.end() - 1);
    for (std::size_t t = 0; t < triangle_count; ++t) {
      const std::uint32_t* c = &table.corners[3 * t];
      const auto tt = static_cast<std::uint32_t>(t);
      sides[fill[c[0]]++] = Side{c[1], 3 * tt};
      sides[fill[c[0]]++] = Side{c[2], 3 * tt + 1};
      sides[fill[c[1]]++] = Side{c[2], 3 * tt + 2};
    }
  }
  table.triangle_edges.resize(3 * triangle_count);
  table.edge_triangles.resize(3 * triangle_count);
  table.edge_offsets.clear();
  table.edge_vertices.clear();
  std::uint32_t position = 0;
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads)
  for (std::int64_t a = 0; a < static_cast<std::int64_t>(n); ++a)
    std::sort(sides.begin() + side_start[a],
              sides.begin() + side_start[a + 1],
              [](const Side& x, const Side& y) {
                return x.upper != y.upper ? x.upper < y.upper
                                          : x.triangle_side < y.triangle_side;
              });
  for (std::uint32_t a = 0; a < n; ++a) {
    const auto begin = sides.begin() + side_start[a];
    const auto end = sides.begin() + side_start[a + 1];
    for (auto side = begin; side != end; ++side) {
      if (side == begin || side->upper != (side - 1)->upper) {
        table.edge_offsets.push_back(position);
        table.edge_vertices.push_back(a);
        table.edge_vertices.push_back(side->upper);
      }
      const auto edge = static_cast<std::uint32_t>(table.edge_offsets.size() - 1);
      table.triangle_edges[side->triangle_side] = edge;
      table.edge_triangles[position++] = side->triangle_side / 3;
    }
  }
  table.edge_offsets.push_back(position);
}

void
appendTriangleNeighbours(const TriangleTable& table,
                         const std::vector<std::uint8_t>* in_mesh,
                         std::size_t count,
                         std::vector<std::uint32_t>& points,
                         std::vector<std::uint8_t>& mark,
                         float max_size)
{
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t v = points[i];
    for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1]; ++s) {
      const std::uint32_t t = table.vertex_triangles[s];
      if ((in_mesh != nullptr && !(*in_mesh)[t]) || table.size[t] > max_size)
        continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t w = table.corners[3 * t + k];
        if (!mark[w]) {
          mark[w] = 1;
          points.push_back(w);
        }
      }
    }
  }
}

} // namespace pcl_ufm
