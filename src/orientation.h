// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace pcl_ufm {

/** What orienting a triangle set found. */
struct OrientationReport {
  std::size_t components = 0; ///< edge-connected components
  std::size_t conflicts = 0;  ///< edges whose triangles disagree after propagation
  /** With cutting: positions (in the input order) of the triangles removed to make the
   * surface orientable, ascending. */
  std::vector<std::size_t> removed;
  /** Per triangle (after any cut, in the order of the triangles returned): its
   * component, numbered in order of each component's lowest triangle. */
  std::vector<std::uint32_t> component;
};

/** Orients \a triangles (corners into \a xyz, 3 doubles per point) consistently across
 * every edge shared by exactly two of them, component by component, then flips each
 * component so that its signed volume about its centroid is positive (outward on a
 * closed component). Edges in more than two triangles do not connect. Deterministic:
 * each component starts from its lowest-numbered triangle. */
OrientationReport
orientTriangles(std::vector<std::array<std::uint32_t, 3>>& triangles,
                const std::vector<double>& xyz);

/** As orientTriangles, but a non-orientable component (an open surface with a
 * Moebius-like loop) is made orientable: every orientation-reversing loop crosses an
 * edge where the propagated orientations disagree, so one triangle at each such edge
 * (the one later in the input order) is removed, and the rest oriented again. The
 * report's conflicts is then 0 and removed lists what went. */
OrientationReport
orientTrianglesCuttingSeams(std::vector<std::array<std::uint32_t, 3>>& triangles,
                            const std::vector<double>& xyz);

} // namespace pcl_ufm
