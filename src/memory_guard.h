// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

namespace pcl_ufm {

/** Bytes a reconstruction of \a points usable points needs at its peak (the Delaunay
 * triangulation, then the triangle tables), with a margin: measured peaks are 1.3-1.6
 * KB per point on scans and noisy samplings from 10k to 1M points. */
std::size_t
estimatedPeakBytes(std::size_t points);

/** Bytes this process can still allocate: the system's MemAvailable, bounded by the
 * memory limit of its cgroup (v2 or v1) where there is one. 0 when unknown. */
std::size_t
availableMemoryBytes();

} // namespace pcl_ufm
