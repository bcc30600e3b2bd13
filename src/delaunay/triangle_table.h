// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "support/large_array.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcl_ufm {

struct DelaunayFaces;

/** Every Delaunay triangle with what the matching needs, in flat arrays.
 *
 * Triangles are numbered in lexicographic order of their ascending corner triples, so
 * a triangle's number is a canonical tie-break that depends on the points only.
 * Per-vertex lists ("slots") and per-edge lists are CSR arrays. */
struct TriangleTable {
  std::uint32_t vertex_count = 0;

  // --- per triangle t ---
  LargeArray<std::uint32_t> corners; ///< 3t..3t+2, ascending
  LargeArray<float> size;            ///< diameter of the circumcircle (2R); inf if flat
  LargeArray<std::uint8_t> gabriel;  ///< 1: Gabriel face
  /** 2t, 2t + 1: the vertices opposite t in its two Delaunay tetrahedra, lower first
   * (kNoOppositeVertex, the infinite one, last); empty when the faces came without
   * them. */
  LargeArray<std::uint32_t> opposite;
  /** Edge number of each side: 3t + 0 = (c0,c1), 3t + 1 = (c0,c2), 3t + 2 = (c1,c2). */
  LargeArray<std::uint32_t> triangle_edges;
  /** Slot (position in vertex_triangles) of the triangle at each of its corners. */
  LargeArray<std::uint32_t> triangle_slots;

  // --- per vertex v: the Delaunay triangle set D(v), ascending triangle number ---
  LargeArray<std::uint32_t> vertex_offsets;   ///< vertex_count + 1 entries
  LargeArray<std::uint32_t> vertex_triangles; ///< 3 * triangle count entries

  /** vertex_count + 1 entries: the edges (a, b) of vertex a with a < b are
   * vertex_edges[a] .. vertex_edges[a + 1] - 1, by ascending b. */
  LargeArray<std::uint32_t> vertex_edges;

  // --- per edge e (a < b): the triangles on it, ascending ---
  LargeArray<std::uint32_t> edge_vertices; ///< 2e, 2e + 1
  LargeArray<std::uint32_t> edge_offsets;  ///< edge count + 1 entries
  LargeArray<std::uint32_t> edge_triangles;

  std::size_t
  triangleCount() const
  {
    return size.size();
  }
  std::size_t
  edgeCount() const
  {
    return edge_offsets.empty() ? 0 : edge_offsets.size() - 1;
  }
  /** The two corners of triangle t other than v (v must be a corner). */
  void
  otherCorners(std::uint32_t t,
               std::uint32_t v,
               std::uint32_t& a,
               std::uint32_t& b) const
  {
    const std::uint32_t* c = &corners[3 * t];
    if (c[0] == v) {
      a = c[1];
      b = c[2];
    }
    else if (c[1] == v) {
      a = c[0];
      b = c[2];
    }
    else {
      a = c[0];
      b = c[1];
    }
  }
};

/** Builds the table from the Delaunay faces (consumed: \a faces is emptied to free
 * memory early) and the point coordinates (3 doubles per point). The result does not
 * depend on \a threads. */
void
buildTriangleTable(DelaunayFaces& faces,
                   const std::vector<double>& xyz,
                   TriangleTable& table,
                   unsigned int threads = 1);

/** Calls visit(t, a, b) for each triangle t at v with \a in_mesh set, a and b its other
 * corners, in slot order. */
template <class Visit>
void
forEachMeshTriangleAt(const TriangleTable& table,
                      const std::vector<std::uint8_t>& in_mesh,
                      std::uint32_t v,
                      Visit visit)
{
  for (std::uint32_t s = table.vertex_offsets[v]; s < table.vertex_offsets[v + 1];
       ++s) {
    const std::uint32_t t = table.vertex_triangles[s];
    if (!in_mesh[t])
      continue;
    std::uint32_t a, b;
    table.otherCorners(t, v, a, b);
    visit(t, a, b);
  }
}

/** Median of \a sizes (reordered); 0 when it is empty. */
inline float
medianOfSizes(std::vector<float>& sizes)
{
  if (sizes.empty())
    return 0.0f;
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  return sizes[sizes.size() / 2];
}

/** Median size (TriangleTable::size) of the finite-sized triangles t with keep(t); 0
 * when there are none. */
template <class Keep>
float
medianTriangleSize(const TriangleTable& table, Keep keep)
{
  std::vector<float> sizes;
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    if (keep(t) && std::isfinite(table.size[t]))
      sizes.push_back(table.size[t]);
  return medianOfSizes(sizes);
}

/** The same over the listed \a triangles only. */
inline float
medianTriangleSizeOf(const TriangleTable& table,
                     const std::vector<std::uint32_t>& triangles)
{
  std::vector<float> sizes;
  for (const std::uint32_t t : triangles)
    if (std::isfinite(table.size[t]))
      sizes.push_back(table.size[t]);
  return medianOfSizes(sizes);
}

/** Squared length of the longest edge of triangle t. */
double
longestEdgeSquared(const TriangleTable& table,
                   const std::vector<double>& xyz,
                   std::size_t t);

/** Median squared longest edge of the triangles t with keep(t); 0 when there are none.
 */
template <class Keep>
double
medianLongestEdgeSquared(const TriangleTable& table,
                         const std::vector<double>& xyz,
                         Keep keep)
{
  std::vector<double> longest;
  for (std::size_t t = 0; t < table.triangleCount(); ++t)
    if (keep(t))
      longest.push_back(longestEdgeSquared(table, xyz, t));
  if (longest.empty())
    return 0.0;
  std::nth_element(
      longest.begin(), longest.begin() + longest.size() / 2, longest.end());
  return longest[longest.size() / 2];
}

/** Median longest edge of the triangles with \a in_mesh set; 0 when there are none. */
double
medianLongestEdge(const TriangleTable& table,
                  const std::vector<double>& xyz,
                  const std::vector<std::uint8_t>& in_mesh);

/** Diameter of the circle through three points (the smallest sphere through them);
 * +inf for collinear points. */
float
circumcircleDiameter(const double* p, const double* q, const double* r);

/** Appends to \a points the corners of the triangles at its first \a count points
 * (only the triangles with \a in_mesh set, unless it is null, and of at most
 * \a max_size) that \a mark does not have yet, marking them: one ring of neighbours, in
 * the order met. */
void
appendTriangleNeighbours(const TriangleTable& table,
                         const std::vector<std::uint8_t>* in_mesh,
                         std::size_t count,
                         std::vector<std::uint32_t>& points,
                         std::vector<std::uint8_t>& mark,
                         float max_size = std::numeric_limits<float>::infinity());

} // namespace pcl_ufm
