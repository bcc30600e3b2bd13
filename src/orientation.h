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
};

/** Orients \a triangles (corners into \a xyz, 3 doubles per point) consistently across
 * every edge shared by exactly two of them, component by component, then flips each
 * component so that its signed volume about its centroid is positive (outward on a
 * closed component). Edges in more than two triangles do not connect. Deterministic:
 * each component starts from its lowest-numbered triangle. */
OrientationReport
orientTriangles(std::vector<std::array<std::uint32_t, 3>>& triangles,
                const std::vector<double>& xyz);

} // namespace pcl_ufm
