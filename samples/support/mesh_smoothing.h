// SPDX-License-Identifier: GPL-3.0-or-later
// Optional smoothing for the pipeline sample only: the library never moves a point.
#pragma once

#include <pcl_ufm/reconstruct_surface.h>

#include <cstddef>
#include <vector>

namespace pcl_ufm {
namespace samples {

/** Taubin's lambda|mu umbrella smoothing (each pass: move every vertex toward the mean
 * of its edge neighbours by \a lambda, then away by \a mu < 0, which keeps the volume
 * that plain Laplacian smoothing shrinks). Only positions change, so the mesh keeps its
 * triangles and topology; vertices on a boundary edge and vertices in no triangle stay
 * where they are. \a xyz holds x y z floats at \a stride floats per vertex (a PCL
 * cloud's memory: sizeof(PointT) / sizeof(float)). */
void
smoothMesh(float* xyz,
           std::size_t vertex_count,
           std::size_t stride,
           const std::vector<Triangle>& triangles,
           int iterations,
           double lambda = 0.5,
           double mu = -0.53);

} // namespace samples
} // namespace pcl_ufm
