// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl_ufm {
namespace samples {

/** Reads a point cloud from .pcd, .ply (ascii or binary; float or double x, y, z) or
 * .xyz / .txt (`x y z [nx ny nz]` per line, '#' comments). Normals are read when the
 * file has them (nx, ny, nz or normal_x, ...), else left NaN; has_normals tells.
 * Returns false with a readable \a error (missing file, unknown extension, malformed
 * content, no x/y/z fields). Never allocates a size declared in a header before the
 * data is there to back it. */
bool
loadPointCloud(const std::string& path,
               pcl::PointCloud<pcl::PointNormal>& cloud,
               bool& has_normals,
               std::string& error);

/** Writes x y z [nx ny nz] per line with 9 significant digits. */
bool
savePointCloudXYZ(const std::string& path,
                  const pcl::PointCloud<pcl::PointNormal>& cloud,
                  bool with_normals,
                  std::string& error);

/** Lower-case extension with the dot (".ply"), or "" when there is none. */
std::string
fileExtension(const std::string& path);

} // namespace samples
} // namespace pcl_ufm
