// SPDX-License-Identifier: GPL-3.0-or-later
// Fidelity figures of a triangle mesh: how far its surface strays from a truth mesh
// and from the points it was built from, and how many of its faces are webs (long
// edges with no short way round them on the rest of the surface). PCL-free and
// CGAL-free: CGAL stays in src/.
#pragma once

#include <pcl_ufm/export.h>
#include <pcl_ufm/reconstruct_surface.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace pcl_ufm {

/** Tuning of computeMeshFidelity. */
struct MeshFidelityParameters {
  /** With a truth: the mesh's area counts as far where it is farther than this
   * fraction of the truth's bounding-box diagonal from the truth. Default 0.005. */
  double truth_far_fraction = 0.005;

  /** The mesh's area counts as far from the points where it is farther than this many
   * median spacings from every input point. Default 10. */
  double points_far_spacings = 10.0;

  /** Area samples on each measured surface (the mesh, and the truth), at least: each
   * face gets its share of them by area, rounded up, and never fewer than one.
   * Default 1,000,000. */
  std::size_t surface_samples = 1000000;

  /** Seed of the samples' generator (one stream per face: the samples do not depend on
   * the threads). Default 1. */
  std::uint64_t seed = 1;

  /** Neighbours whose distances give a point's local spacing (their median). Default
   * 6. */
  std::size_t spacing_neighbours = 6;

  /** An edge (a, b) is long when |ab| > long_edge_factor * min(s(a), s(b)), s the
   * local spacing. Default 4. */
  double long_edge_factor = 4.0;

  /** A long edge (a, b) is a web edge when no path of edges that are not long joins a
   * to b within web_detour_factor * |ab|. Default 3. */
  double web_detour_factor = 3.0;

  /** Worker threads (0: one per core). The figures do not depend on it. */
  unsigned int number_of_threads = 0;
};

/** The figures. Distances without a truth are in median spacings of the input points;
 * with one, in fractions of the truth's bounding-box diagonal. Distances from a surface
 * are area-weighted: the surface is sampled by area (MeshFidelityParameters::
 * surface_samples, one generator stream per face) and each sample stands for its share
 * of its face's area; a maximum also takes every vertex, edge midpoint and face
 * centroid, so that a small face far off is never missed. Faces with a corner out of
 * range, a repeated corner, a non-finite coordinate or zero area are left out of every
 * distance (counted in unmeasured_faces). NaN: not computed (no truth, no points, no
 * measurable face). */
struct MeshFidelity {
  /** Mesh faces left out of the distances (see above). */
  std::size_t unmeasured_faces = 0;
  /** Samples taken on the mesh's faces. */
  std::size_t mesh_samples = 0;

  // --- against the truth mesh (only when one is given) ---
  /** Whether a truth mesh with a measurable face was given. */
  bool has_truth = false;
  /** Truth faces left out (as unmeasured_faces); the truth's samples. */
  std::size_t unmeasured_truth_faces = 0;
  std::size_t truth_samples = 0;
  /** Bounding-box diagonal of the vertices of the truth's measured faces, in the units
   * of the coordinates: the unit of the truth distances. */
  double truth_diagonal = std::numeric_limits<double>::quiet_NaN();
  /** From the mesh's surface to the nearest point of the truth: largest, 99.9th
   * percentile by area, mean by area. */
  double truth_distance_max = std::numeric_limits<double>::quiet_NaN();
  double truth_distance_p999 = std::numeric_limits<double>::quiet_NaN();
  double truth_distance_mean = std::numeric_limits<double>::quiet_NaN();
  /** Where on the mesh truth_distance_max is met, in the mesh's coordinates: the place
   * to look at first. */
  std::array<double, 3> truth_distance_max_at = {
      std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN()};
  /** Share of the mesh's area farther than truth_far_fraction from the truth, 0..1. */
  double truth_far_area_share = std::numeric_limits<double>::quiet_NaN();
  /** From the truth's surface to the nearest point of the mesh: largest, mean by area
   * (what the mesh misses of the truth). */
  double truth_to_mesh_distance_max = std::numeric_limits<double>::quiet_NaN();
  double truth_to_mesh_distance_mean = std::numeric_limits<double>::quiet_NaN();

  // --- against the input points (when at least two are finite) ---
  /** Median over the finite input points of the distance to the nearest other point,
   * in the units of the coordinates: the unit of the figures below. */
  double median_spacing = std::numeric_limits<double>::quiet_NaN();
  /** From the mesh's surface to the nearest input point: largest, 99.9th percentile by
   * area. */
  double points_distance_max_spacings = std::numeric_limits<double>::quiet_NaN();
  double points_distance_p999_spacings = std::numeric_limits<double>::quiet_NaN();
  /** Share of the mesh's area farther than points_far_spacings from every input point,
   * 0..1. */
  double points_far_area_share = std::numeric_limits<double>::quiet_NaN();
  /** The longest edge of a face with usable corners. */
  double longest_edge_spacings = std::numeric_limits<double>::quiet_NaN();

  /** Webs. The local spacing s(p) of an input point is the median of its distances to
   * its spacing_neighbours nearest other input points (for an even count the mean of
   * the middle two); a mesh vertex takes the local spacing of its nearest input point
   * (itself, when the vertices are the input points). A mesh edge (a, b) is long when
   * |ab| > long_edge_factor * min(s(a), s(b)). A long edge is a web edge when the
   * shortest path from a to b along the mesh's edges that are not long is longer than
   * web_detour_factor * |ab|, or does not exist. A web triangle is a face with at least
   * one web edge. A lid over an unscanned round opening has long edges but a short way
   * round along the opening's rim (at most pi/2 times the chord): no web. A bridge
   * between parts near in space but far apart along the surface (a hand joined to a
   * head), or a sail to a stray point, has none. Edges come from the faces with usable
   * corners (in range, distinct, finite), zero-area faces included. */
  std::size_t long_edges = 0;
  std::size_t web_edges = 0;
  std::size_t web_triangles = 0;
  /** The longest web edge in median spacings; 0 when there is none. */
  double longest_web_edge_spacings = 0.0;
  /** The web triangles, as indices into the faces, ascending. */
  std::vector<std::uint32_t> web_faces;
  /** The web edges, as (lower, higher) vertex index pairs, ascending. */
  std::vector<std::array<std::uint32_t, 2>> web_edge_vertices;

  /** Empty unless a figure could not be computed (then it keeps its default and this
   * says why). */
  std::string failure_message;
};

/** Fidelity figures of \a faces over \a vertex_xyz against the points \a input_xyz it
 * was built from (3 doubles per vertex and per point; empty: no spacing or web figure).
 * Deterministic for any number of threads; never throws (see failure_message). */
PCL_UFM_EXPORT MeshFidelity
computeMeshFidelity(
    const std::vector<double>& vertex_xyz,
    const std::vector<Triangle>& faces,
    const std::vector<double>& input_xyz,
    const MeshFidelityParameters& parameters = MeshFidelityParameters());

/** The same, and the distances between the mesh and the truth mesh \a truth_faces over
 * \a truth_xyz. */
PCL_UFM_EXPORT MeshFidelity
computeMeshFidelity(
    const std::vector<double>& vertex_xyz,
    const std::vector<Triangle>& faces,
    const std::vector<double>& input_xyz,
    const std::vector<double>& truth_xyz,
    const std::vector<Triangle>& truth_faces,
    const MeshFidelityParameters& parameters = MeshFidelityParameters());

} // namespace pcl_ufm
