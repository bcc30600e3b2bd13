// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>

namespace pcl_ufm {
namespace samples {

/** Which fields a point file had for every point, and what reading them found. */
struct PointFields {
  bool normals = false; ///< nx ny nz / normal_x ... (finite)
  bool colours = false; ///< red green blue, or a PCD's rgb / rgba
  /** Coordinates and normal components finite but beyond float's range (|v| >
   * FLT_MAX, about 3.4e38), read as NaN: their points are skipped like non-finite
   * ones. The tools warn with warnOutOfRangeValues(). */
  std::size_t out_of_range_values = 0;
};

/** The packed colour field of a cloud blob (rgb or rgba: 4 bytes, float or uint32, blue
 * in the lowest byte), or nullptr. */
const pcl::PCLPointField*
findColourField(const pcl::PCLPointCloud2& blob);

/** Reads a point cloud from .pcd (ascii: every value must be a number; binary;
 * binary_compressed), .ply (ascii or binary; float or double x, y, z), .xyz / .txt
 * (`x y z [nx ny nz]` per line, '#' comments) or .obj (its `v x y z [r g b]` lines and
 * `vn` lines, faces ignored). Normals are read when the file has them, else left NaN;
 * colours when it has them, else white; \a fields tells which. Returns false with a
 * readable \a error (missing file, unknown extension, malformed content, no x/y/z
 * fields). Never allocates a size declared in a header before the data is there to
 * back it. */
bool
loadPointCloud(const std::string& path,
               pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
               PointFields& fields,
               std::string& error);

/** The same, positions and normals only. */
bool
loadPointCloud(const std::string& path,
               pcl::PointCloud<pcl::PointNormal>& cloud,
               PointFields& fields,
               std::string& error);

/** When \a count > 0, prints on stderr that reading \a path took \a count values
 * beyond float's range as NaN, and \a consequence ("their points are skipped"):
 * `warning: PATH: N values out of float range (|v| > 3.4e38) read as NaN: ...`. */
void
warnOutOfRangeValues(const std::string& path,
                     std::size_t count,
                     const char* consequence);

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
