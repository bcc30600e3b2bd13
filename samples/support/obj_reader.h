// SPDX-License-Identifier: GPL-3.0-or-later
// Internal to the sample support library: the Wavefront OBJ reader, shared by the mesh
// reader and the point cloud reader (an OBJ's `v` lines are a cloud).
#pragma once

#include "support/ply_reader.h"

#include <string>
#include <string_view>

namespace pcl_ufm {
namespace samples {
namespace detail {

/** Parses Wavefront OBJ text: `v x y z [r g b]` (the common vertex colour extension,
 * reals 0-1), `vn` normals (kept per vertex when there is exactly one per `v`, as
 * PCL's and our writers write them), and `f a b c ...` with a, a/t, a//n or a/t/n
 * corners, 1-based or negative (relative to the last vertex); other statements are
 * ignored. */
bool
readObj(std::string_view contents, MeshData& data, std::string& problem);

} // namespace detail
} // namespace samples
} // namespace pcl_ufm
