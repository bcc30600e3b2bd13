// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pcl_ufm/export.h>

#include <functional>

namespace pcl_ufm {

/** The stages of one reconstruction, in the order they run (as in StageTimes). */
enum class Stage {
  preparation,       ///< finite check, duplicate merging, memory estimate
  delaunay,          ///< CGAL 3D Delaunay construction
  extraction,        ///< triangles, Gabriel tests, adjacency tables
  geometric_index,   ///< point normals and the triangles' agreement
  initial_umbrellas, ///< first umbrella at every point
  iterations,        ///< the matching loop
  closing,           ///< closing what the matching left open
  output             ///< orientation and index mapping
};

/** Short lower-case name of a stage, for reports and progress lines. */
PCL_UFM_EXPORT const char*
toString(Stage stage);

/** Called from the thread that runs the reconstruction: at the start of every stage
 * (fraction 0), during the long ones (Delaunay insertion, iterations, closing) with the
 * fraction of that stage done in [0, 1], and once at the end (Stage::output, 1). Return
 * false to cancel: the reconstruction then stops at the next check (within a fraction
 * of a second), returns no triangle and reports Failure::cancelled. The stages skipped
 * by the parameters (geometric index, closing) are not reported. */
using ProgressCallback = std::function<bool(Stage stage, double fraction)>;

} // namespace pcl_ufm
