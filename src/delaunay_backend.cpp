// SPDX-License-Identifier: GPL-3.0-or-later
#include "delaunay_backend.h"

#include "gabriel_test.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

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
                     std::string& error,
                     unsigned int threads,
                     const StageProgress& progress)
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
      // What CGAL's range insertion of (point, index) pairs does, spelled out so that
      // progress can be reported and a cancel honoured between points: a Hilbert sort,
      // then each point located from the vertex inserted before it.
      using PointWithIndex = std::pair<Kernel::Point_3, std::uint32_t>;
      CGAL::spatial_sort(
          points.begin(),
          points.end(),
          CGAL::Spatial_sort_traits_adapter_3<
              Kernel, CGAL::First_of_pair_property_map<PointWithIndex>>());
      constexpr std::size_t kPointsPerReport = 16384;
      Delaunay::Vertex_handle hint;
      for (std::size_t i = 0; i < n; ++i) {
        if (i % kPointsPerReport == 0 && progress &&
            !progress(static_cast<double>(i) / static_cast<double>(n))) {
          faces = DelaunayFaces();
          faces.cancelled = true;
          return true;
        }
        const Delaunay::Vertex_handle vertex =
            triangulation.insert(points[i].first, hint);
        // A point equal to one already inserted returns that vertex: the input is
        // distinct, so this never relabels.
        vertex->info() = points[i].second;
        hint = vertex;
      }
    }
    faces.dimension = triangulation.dimension();
    // Gabriel tests assume dimension 3.
    if (faces.dimension < 3)
      return true;

    // Each finite face once, with the vertices opposite it in its two cells; the
    // triangulation is freed before the Gabriel tests, which need only these arrays.
    const std::size_t facet_count = triangulation.number_of_finite_facets();
    faces.corners.reserve(3 * facet_count);
    std::vector<std::uint32_t>& opposite = faces.opposite;
    opposite.reserve(2 * facet_count);
    const auto vertexIndex = [&triangulation](Delaunay::Vertex_handle vertex) {
      return triangulation.is_infinite(vertex) ? kNoOppositeVertex : vertex->info();
    };
    for (auto facet = triangulation.finite_facets_begin();
         facet != triangulation.finite_facets_end();
         ++facet) {
      const auto cell = facet->first;
      const int facing = facet->second;
      std::uint32_t corner[3];
      for (int k = 0; k < 3; ++k)
        corner[k] = cell->vertex(Delaunay::vertex_triple_index(facing, k))->info();
      std::sort(corner, corner + 3);
      faces.corners.insert(faces.corners.end(), corner, corner + 3);
      const auto neighbour = cell->neighbor(facing);
      opposite.push_back(vertexIndex(cell->vertex(facing)));
      opposite.push_back(
          vertexIndex(neighbour->vertex(triangulation.mirror_index(cell, facing))));
    }
    Delaunay().swap(triangulation);
    faces.gabriel = gabrielFlags(xyz, faces.corners, opposite, threads);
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
