// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hole_closing.h"
#include "matching_indices.h"
#include "piece_absorption.h"
#include "progress_reporter.h"
#include "triangle_table.h"
#include "volumetric_closing.h"

#include <cstdint>
#include <vector>

namespace pcl_ufm {

/** What closing the matched surface did, over all its passes. */
struct SurfaceClosingReport {
  VolumetricReport volume;             ///< both volumetric passes, summed
  std::size_t volumetric_retry_regions = 0; ///< clusters in the second volumetric pass
  ClosingReport exact;                 ///< both exact passes, merged
  std::size_t crossing_removed = 0;    ///< triangles off edges in more than two
  AbsorptionReport absorption;         ///< small pieces and lone points put on the surface
  bool cancelled = false;              ///< the progress callback said stop
};

/** Closes what the matching left open (../ALGORITHM.md section 8b): large open regions
 * through the volume, then every region as an exact problem; where the exact problems
 * leave points open, their clusters (any size) go through the volume once more and the
 * exact closing runs again; last, no edge keeps more than two triangles.
 * \a outward gets the outward sides the volume knows (see closeLargeRegionsByVolume).
 * On a cancel the mesh is left partly closed and the report says so. The result does
 * not depend on \a threads. */
SurfaceClosingReport
closeSurface(const TriangleTable& table,
             const std::vector<double>& xyz,
             const MatchingIndices& indices,
             std::vector<std::uint8_t>& in_mesh,
             std::vector<std::int8_t>& outward,
             ProgressReporter& progress,
             unsigned int threads);

} // namespace pcl_ufm
