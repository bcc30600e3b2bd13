// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_ufm {

/** The finite faces of the 3D Delaunay triangulation of a point set, as flat arrays.
 * Triangle t has corners corners[3t..3t+2] in ascending order; their order across
 * triangles is whatever the triangulation's iteration gave (canonicalised later). */
struct DelaunayFaces {
  int dimension = -1;                 ///< of the triangulation: 3 unless degenerate
  std::vector<std::uint32_t> corners; ///< 3 per triangle, ascending within a triangle
  std::vector<std::uint8_t> gabriel;  ///< 1 per triangle: its diametral ball is empty
};

/** Builds the Delaunay triangulation of \a xyz (3 doubles per point, all finite and
 * distinct) with CGAL's exact predicates, extracts its finite faces and frees it.
 * Returns false with \a error set when CGAL fails or memory runs out. A dimension below
 * 3 is not an error here: faces are then left empty and \a faces.dimension tells. */
bool
computeDelaunayFaces(const std::vector<double>& xyz,
                     DelaunayFaces& faces,
                     std::string& error);

} // namespace pcl_ufm
