// SPDX-License-Identifier: GPL-3.0-or-later
#include "surface_closing.h"

#include <algorithm>

namespace pcl_ufm {

SurfaceClosingReport
closeSurface(const TriangleTable& table,
             const std::vector<double>& xyz,
             const MatchingIndices& indices,
             std::vector<std::uint8_t>& in_mesh,
             std::vector<std::int8_t>& outward,
             ProgressReporter& progress,
             unsigned int threads)
{
  SurfaceClosingReport report;
  VolumetricReport& volume = report.volume;
  ClosingReport& closing = report.exact;
  volume = closeLargeRegionsByVolume(table,
                                     xyz,
                                     indices,
                                     in_mesh,
                                     outward,
                                     kVolumetricRegionPoints,
                                     kVolumetricBatchPoints,
                                     threads);
  closing = closeHoles(table, indices, in_mesh, ClosingLimits(), progress.stage(Stage::closing));
  if (progress.cancelled()) {
    report.cancelled = true;
    return report;
  }
  // A region the exact closing could not solve at any growth has no manifold fill of
  // its own triangles (on the dragon: unsatisfiable even as SAT, with the region grown
  // six rings). The boundary of a set of tetrahedra always closes: such regions go
  // through the volume once more, at any size, and the exact closing then makes that
  // boundary manifold.
  if (closing.unclosed_points > 0) {
    const VolumetricReport retry =
        closeLargeRegionsByVolume(
            table, xyz, indices, in_mesh, outward, 1, kVolumetricBatchPoints, threads);
    const ClosingReport second =
        closeHoles(table, indices, in_mesh, ClosingLimits(), [&progress](double) {
          return progress.report(Stage::closing, 1.0);
        });
    if (progress.cancelled()) {
      report.cancelled = true;
      return report;
    }
    report.volumetric_retry_regions = retry.regions;
    volume.points += retry.points;
    volume.batches += retry.batches;
    volume.added_triangles += retry.added_triangles;
    volume.removed_triangles += retry.removed_triangles;
    // The first pass's unclosed regions count once, as the second pass's regions.
    closing.regions = closing.closed_regions + second.regions;
    closing.closed_regions += second.closed_regions;
    closing.unclosed_regions = second.unclosed_regions;
    closing.largest_region = std::max(closing.largest_region, second.largest_region);
    closing.added_triangles += second.added_triangles;
    closing.removed_triangles += second.removed_triangles;
    closing.closed_points += second.closed_points;
  }
  // Where a region of the volume's boundary found no manifold fix, the boundary may
  // still cross itself at an edge: never output that.
  report.crossing_removed = removeNonManifoldEdges(table, indices, in_mesh);
  // Bubbles of a tetrahedron or two the cut left beside the surface, and points on no
  // triangle: each point onto the surface by a tetrahedron of its own.
  report.absorption = absorbSmallPieces(table, xyz, in_mesh, outward);
  return report;
}

} // namespace pcl_ufm
