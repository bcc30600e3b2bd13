// SPDX-License-Identifier: GPL-3.0-or-later
#include "delaunay_backend.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <new>
#include <utility>

namespace pcl_ufm {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

} // namespace

bool
computeDelaunayFaces(const std::vector<double>& xyz,
                     DelaunayFaces& faces,
                     std::string& error)
{
  faces = DelaunayFaces();
  const std::size_t n = xyz.size() / 3;
  try {
    Delaunay triangulation;
    {
      std::vector<std::pair<Kernel::Point_3, std::uint32_t>> points;
      points.reserve(n);
      for (std::size_t i = 0; i < n; ++i)
        points.emplace_back(Kernel::Point_3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]),
                            static_cast<std::uint32_t>(i));
      // Range insertion of (point, index) pairs: spatially sorted, keeps the index.
      triangulation.insert(points.begin(), points.end());
    }
    faces.dimension = triangulation.dimension();
    // is_Gabriel assumes dimension 3 (its precondition vanishes under NDEBUG).
    if (faces.dimension < 3)
      return true;

    const std::size_t facet_count = triangulation.number_of_finite_facets();
    faces.corners.reserve(3 * facet_count);
    faces.gabriel.reserve(facet_count);
    for (auto facet = triangulation.finite_facets_begin();
         facet != triangulation.finite_facets_end();
         ++facet) {
      const auto cell = facet->first;
      const int opposite = facet->second;
      std::uint32_t corner[3];
      for (int k = 0; k < 3; ++k)
        corner[k] =
            cell->vertex(Delaunay::vertex_triple_index(opposite, k))->info();
      std::sort(corner, corner + 3);
      faces.corners.insert(faces.corners.end(), corner, corner + 3);
      faces.gabriel.push_back(triangulation.is_Gabriel(cell, opposite) ? 1 : 0);
    }
  } catch (const std::bad_alloc&) {
    faces = DelaunayFaces();
    error = "out of memory while building the Delaunay triangulation";
    return false;
  } catch (const CGAL::Failure_exception& exception) {
    faces = DelaunayFaces();
    error = std::string("CGAL failed in the Delaunay triangulation: ") +
            exception.what();
    return false;
  }
  return true;
}

} // namespace pcl_ufm
