// SPDX-License-Identifier: GPL-3.0-or-later
// Own PCD checks, XYZ: PCL's PCD reader crashes on an empty file, read_XYZ skips lines.
#include "support/point_cloud_io.h"

#include "support/float_narrowing.h"
#include "support/obj_reader.h"
#include "support/ply_reader.h"

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/type_traits.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace pcl_ufm {
namespace samples {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

template <typename PointT>
void
fillCloud(const detail::MeshData& data, pcl::PointCloud<PointT>& cloud)
{
  cloud.clear();
  cloud.resize(data.positions.size());
  const bool normals_read = data.normals.size() == data.positions.size();
  const bool colours_read =
      data.has_colours && data.colours.size() == data.positions.size();
  bool dense = true;
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    PointT& point = cloud[i];
    point.x = data.positions[i][0];
    point.y = data.positions[i][1];
    point.z = data.positions[i][2];
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      point.normal_x = normals_read ? data.normals[i][0] : kNaN;
      point.normal_y = normals_read ? data.normals[i][1] : kNaN;
      point.normal_z = normals_read ? data.normals[i][2] : kNaN;
      point.curvature = 0.0f;
    }
    if constexpr (pcl::traits::has_color_v<PointT>) {
      point.r = colours_read ? data.colours[i][0] : 255;
      point.g = colours_read ? data.colours[i][1] : 255;
      point.b = colours_read ? data.colours[i][2] : 255;
      point.a = 255;
    }
    dense = dense && std::isfinite(point.x) && std::isfinite(point.y) &&
            std::isfinite(point.z);
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = dense;
}

bool
loadPly(const std::string& path, detail::MeshData& data, std::string& problem)
{
  std::string contents;
  return detail::readFileContents(path, contents, problem) &&
         detail::readPly(contents, false, data, problem);
}

/** The `v` lines (with colours, and `vn` normals when one per vertex) of an OBJ. */
bool
loadObj(const std::string& path, detail::MeshData& data, std::string& problem)
{
  std::string contents;
  if (!detail::readFileContents(path, contents, problem) ||
      !detail::readObj(contents, data, problem))
    return false;
  data.triangles.clear();
  return true;
}

/** `x y z [nx ny nz]` per line; '#' starts a comment. */
bool
loadXyz(const std::string& path, detail::MeshData& data, std::string& problem)
{
  std::string contents;
  if (!detail::readFileContents(path, contents, problem))
    return false;
  // Bounded by the data: at most one point per line.
  const auto line_count = std::count(contents.begin(), contents.end(), '\n') + 1;
  data.positions.reserve(static_cast<std::size_t>(line_count));
  data.normals.reserve(static_cast<std::size_t>(line_count));
  bool every_point_has_normal = true;
  detail::LineCursor lines(contents);
  std::string_view line;
  std::vector<std::string_view> tokens;
  while (lines.next(line)) {
    detail::splitWhitespace(line, tokens);
    detail::dropComment(tokens);
    if (tokens.empty())
      continue;
    const std::string where = "line " + std::to_string(lines.lineNumber()) + ": ";
    double values[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      double value = 0.0;
      if (!detail::parseReal(tokens[i], value)) {
        problem = where + detail::quoted(tokens[i]) + " is not a number";
        return false;
      }
      if (i < 6)
        values[i] = value;
    }
    if (tokens.size() != 3 && tokens.size() != 6) {
      problem = where + "expected 3 numbers (x y z) or 6 (x y z nx ny nz), found " +
                std::to_string(tokens.size());
      return false;
    }
    data.positions.push_back(detail::narrowToFloat3(values, data.out_of_range_values));
    const bool with_normal = tokens.size() == 6;
    data.normals.push_back(
        with_normal ? detail::narrowToFloat3(values + 3, data.out_of_range_values)
                    : detail::Vector3f{kNaN, kNaN, kNaN});
    every_point_has_normal = every_point_has_normal && with_normal &&
                             std::isfinite(data.normals.back()[0]) &&
                             std::isfinite(data.normals.back()[1]) &&
                             std::isfinite(data.normals.back()[2]);
  }
  if (data.positions.empty()) {
    problem = "the file contains no points";
    return false;
  }
  data.has_normals = every_point_has_normal;
  return true;
}

const pcl::PCLPointField*
findField(const pcl::PCLPointCloud2& blob, const char* name, const char* other_name)
{
  for (const pcl::PCLPointField& field : blob.fields)
    if (field.name == name || field.name == other_name)
      return &field;
  return nullptr;
}

bool
checkField(const pcl::PCLPointField& field,
           const pcl::PCLPointCloud2& blob,
           std::string& problem)
{
  const std::size_t size = field.datatype == pcl::PCLPointField::FLOAT32   ? 4
                           : field.datatype == pcl::PCLPointField::FLOAT64 ? 8
                                                                           : 0;
  if (size == 0) {
    problem = "field '" + field.name + "' is neither float32 nor float64";
    return false;
  }
  if (field.count != 1) {
    problem = "field '" + field.name + "' has " + std::to_string(field.count) +
              " values per point (1 expected)";
    return false;
  }
  if (static_cast<std::size_t>(field.offset) + size > blob.point_step) {
    problem = "field '" + field.name + "' lies outside the point record";
    return false;
  }
  return true;
}

double
readField(const std::uint8_t* point, const pcl::PCLPointField& field)
{
  if (field.datatype == pcl::PCLPointField::FLOAT32) {
    float value = 0.0f;
    std::memcpy(&value, point + field.offset, sizeof(value));
    return value;
  }
  double value = 0.0;
  std::memcpy(&value, point + field.offset, sizeof(value));
  return value;
}

std::uint32_t
littleEndianWord(const char* bytes)
{
  const auto* b = reinterpret_cast<const unsigned char*>(bytes);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) |
         (static_cast<std::uint32_t>(b[3]) << 24);
}

/** One value of an ascii PCD line: its field's TYPE letter and SIZE, the field's
 * number and which of its COUNT values it is. */
struct PcdValueSlot {
  char type;
  std::int64_t size;
  std::size_t field;
  std::size_t element;
};

/** A value of an ascii PCD float32 field whose text is beyond float's range: PCL's
 * reader stores static_cast<float>(atof(text)) for it, undefined behaviour. */
struct PcdOutOfRange {
  std::uint64_t point;
  std::size_t field;
  std::size_t element;
};

/** Checks ascii PCD data strictly: one point per non-empty line, each with one token
 * per value, each a number of its field's type, and as many points as declared. PCL's
 * reader accepts anything: where `istringstream >> value` fails it falls back to
 * atof(), which gives 0 for a word and 1.5 for "1.5abc", without a message. The
 * float32 values beyond float's range go to \a out_of_range. */
bool
checkAsciiPcdData(std::string_view data,
                  std::size_t first_line_number,
                  const std::vector<PcdValueSlot>& slots,
                  std::uint64_t declared_points,
                  std::vector<PcdOutOfRange>& out_of_range,
                  std::string& problem)
{
  detail::LineCursor lines(data);
  std::string_view line;
  std::vector<std::string_view> tokens;
  std::uint64_t points = 0;
  while (lines.next(line)) {
    detail::splitWhitespace(line, tokens);
    if (tokens.empty())
      continue;
    const std::string where =
        "PCD data line " + std::to_string(first_line_number + lines.lineNumber() - 1) +
        ": ";
    if (tokens.size() != slots.size()) {
      problem = where + "expected " + std::to_string(slots.size()) + " values, found " +
                std::to_string(tokens.size());
      return false;
    }
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const char type = slots[i].type;
      double real = 0.0;
      std::int64_t integer = 0;
      // Real fields may be nan or inf (PCL writes "nan"); integer fields may not.
      const bool ok = type == 'F' ? detail::parseReal(tokens[i], real)
                                  : detail::parseInteger(tokens[i], integer) &&
                                        (type == 'I' || integer >= 0);
      if (!ok) {
        problem = where + detail::quoted(tokens[i]) + " is not " +
                  (type == 'F'   ? "a number"
                   : type == 'I' ? "an integer"
                                 : "an unsigned integer");
        return false;
      }
      if (type == 'F' && slots[i].size == 4 && detail::isBeyondFloatRange(real))
        out_of_range.push_back({points, slots[i].field, slots[i].element});
    }
    ++points;
  }
  if (points != declared_points) {
    problem = "the PCD header declares " + std::to_string(declared_points) +
              " points but the data has " + std::to_string(points);
    return false;
  }
  return true;
}

/** Checks a PCD header and that its data can be there, before PCL's reader sees the
 * file: PCL 1.13 crashes on some malformed headers (an unknown keyword, a missing
 * FIELDS line) and allocates whatever POINTS declares. */
bool
checkPcdFile(std::string_view contents,
             std::uint64_t& point_count,
             std::vector<PcdOutOfRange>& out_of_range,
             std::string& problem)
{
  detail::LineCursor lines(contents);
  std::string_view line;
  std::vector<std::string_view> tokens;
  std::vector<std::int64_t> sizes, counts;
  std::size_t field_count = 0, type_count = 0;
  std::vector<char> types;
  std::int64_t width = -1, height = 1, points = -1;
  std::string data_kind;
  bool types_valid = true;
  while (data_kind.empty() && lines.next(line)) {
    detail::splitWhitespace(line, tokens);
    if (tokens.empty() || tokens[0][0] == '#')
      continue;
    const std::string where =
        "PCD header line " + std::to_string(lines.lineNumber()) + ": ";
    const std::string_view keyword = tokens[0];
    const auto integers = [&](std::vector<std::int64_t>& values) {
      values.clear();
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        std::int64_t value = 0;
        if (!detail::parseInteger(tokens[i], value) || value < 0)
          return false;
        values.push_back(value);
      }
      return !values.empty();
    };
    std::vector<std::int64_t> values;
    bool ok = true;
    if (keyword == "VERSION")
      ok = tokens.size() == 2;
    else if (keyword == "FIELDS" || keyword == "COLUMNS")
      ok = (field_count = tokens.size() - 1) > 0;
    else if (keyword == "SIZE") {
      ok = integers(sizes);
      for (const std::int64_t size : sizes)
        ok = ok && (size == 1 || size == 2 || size == 4 || size == 8);
    }
    else if (keyword == "TYPE") {
      type_count = tokens.size() - 1;
      types.clear();
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        types_valid =
            types_valid && (tokens[i] == "I" || tokens[i] == "U" || tokens[i] == "F");
        types.push_back(tokens[i][0]);
      }
      ok = type_count > 0 && types_valid;
    }
    else if (keyword == "COUNT") {
      ok = integers(counts);
      for (const std::int64_t count : counts)
        ok = ok && count > 0;
    }
    else if (keyword == "WIDTH" || keyword == "HEIGHT" || keyword == "POINTS") {
      ok = integers(values) && values.size() == 1;
      if (ok)
        (keyword == "WIDTH"    ? width
         : keyword == "HEIGHT" ? height
                               : points) = values[0];
    }
    else if (keyword == "VIEWPOINT") {
      double ignored = 0.0;
      ok = tokens.size() == 8;
      for (std::size_t i = 1; ok && i < tokens.size(); ++i)
        ok = detail::parseReal(tokens[i], ignored);
    }
    else if (keyword == "DATA") {
      ok = tokens.size() == 2 && (tokens[1] == "ascii" || tokens[1] == "binary" ||
                                  tokens[1] == "binary_compressed");
      if (ok)
        data_kind = std::string(tokens[1]);
    }
    else {
      problem = where + "unknown keyword " + detail::quoted(keyword) +
                " (not a valid PCD header)";
      return false;
    }
    if (!ok) {
      problem = where + "malformed " + std::string(keyword) + " line";
      return false;
    }
  }
  if (data_kind.empty() || field_count == 0 || width < 0 || points < 0) {
    problem = "the PCD header lacks a FIELDS, WIDTH, POINTS or DATA line";
    return false;
  }
  if (counts.empty())
    counts.assign(field_count, 1);
  if (sizes.size() != field_count || type_count != field_count ||
      counts.size() != field_count) {
    problem = "the PCD header's FIELDS, SIZE, TYPE and COUNT lines differ in length";
    return false;
  }
  constexpr std::int64_t kLimit = std::int64_t{1} << 40;
  if (width > kLimit || height > kLimit || width * height != points) {
    problem = "the PCD header's POINTS is not WIDTH x HEIGHT";
    return false;
  }
  std::uint64_t point_bytes = 0, values_per_point = 0;
  for (std::size_t i = 0; i < field_count; ++i) {
    if (counts[i] > (1 << 20)) {
      problem = "a PCD field COUNT is implausibly large";
      return false;
    }
    point_bytes += static_cast<std::uint64_t>(sizes[i] * counts[i]);
    values_per_point += static_cast<std::uint64_t>(counts[i]);
  }
  const std::uint64_t remaining = lines.remainingBytes();
  const auto declared = static_cast<std::uint64_t>(points);
  const std::string too_small = "the PCD header declares " + std::to_string(points) +
                                " points but only " + std::to_string(remaining) +
                                " bytes of data follow (truncated or corrupt file)";
  if (data_kind == "binary" && declared > remaining / point_bytes) {
    problem = too_small;
    return false;
  }
  // An ascii value takes at least 2 bytes (a digit and a separator).
  if (data_kind == "ascii" && declared > (remaining + 1) / (2 * values_per_point)) {
    problem = too_small;
    return false;
  }
  if (data_kind == "ascii") {
    std::vector<PcdValueSlot> slots;
    for (std::size_t i = 0; i < field_count; ++i)
      for (std::int64_t element = 0; element < counts[i]; ++element)
        slots.push_back({types[i], sizes[i], i, static_cast<std::size_t>(element)});
    if (!checkAsciiPcdData(contents.substr(contents.size() - remaining),
                           lines.lineNumber() + 1,
                           slots,
                           declared,
                           out_of_range,
                           problem))
      return false;
  }
  if (data_kind == "binary_compressed") {
    const char* data = contents.data() + (contents.size() - remaining);
    if (remaining < 8) {
      problem = too_small;
      return false;
    }
    const std::uint64_t compressed = littleEndianWord(data);
    const std::uint64_t uncompressed = littleEndianWord(data + 4);
    // LZF expands at most about 90 times (a 3-byte reference copies 264 bytes).
    if (compressed + 8 > remaining || uncompressed != declared * point_bytes ||
        uncompressed > 90 * compressed + 1024) {
      problem = "the compressed PCD data sizes do not match the header or the file "
                "(truncated or corrupt file)";
      return false;
    }
  }
  point_count = declared;
  return true;
}

/** PCL's PCD reader, then our own field conversion: it takes float64 as well as
 * float32 x, y, z and normals, where pcl::fromPCLPointCloud2 needs exact types. */
bool
loadPcd(const std::string& path,
        detail::MeshData& data,
        std::uint32_t& width_out,
        std::uint32_t& height_out,
        std::string& problem)
{
  std::uint64_t declared_points = 0;
  std::vector<PcdOutOfRange> out_of_range;
  {
    std::string contents;
    if (!detail::readFileContents(path, contents, problem) ||
        !checkPcdFile(contents, declared_points, out_of_range, problem))
      return false;
  }
  pcl::PCLPointCloud2 blob;
  int result = -1;
  try {
    result = pcl::io::loadPCDFile(path, blob);
  }
  catch (const std::exception& exception) {
    problem = std::string("PCL's PCD reader failed: ") + exception.what();
    return false;
  }
  if (result < 0) {
    problem = "PCL's PCD reader failed (malformed or unsupported PCD file)";
    return false;
  }
  const pcl::PCLPointField* position[3] = {
      findField(blob, "x", "x"), findField(blob, "y", "y"), findField(blob, "z", "z")};
  const pcl::PCLPointField* normal[3] = {findField(blob, "normal_x", "nx"),
                                         findField(blob, "normal_y", "ny"),
                                         findField(blob, "normal_z", "nz")};
  for (const pcl::PCLPointField* field : position)
    if (!field) {
      problem = "the PCD file has no x, y, z fields";
      return false;
    }
  for (const pcl::PCLPointField* field : position)
    if (!checkField(*field, blob, problem))
      return false;
  const bool with_normals = normal[0] && normal[1] && normal[2];
  if (with_normals)
    for (const pcl::PCLPointField* field : normal)
      if (!checkField(*field, blob, problem))
        return false;
  const std::uint64_t width = blob.width, height = blob.height;
  if (width == 0 || height == 0) {
    problem = "the file contains no points";
    return false;
  }
  // PCL only warns when ascii data holds fewer points than declared.
  if (width * height != declared_points) {
    problem = "PCL's PCD reader got " + std::to_string(width * height) + " of the " +
              std::to_string(declared_points) +
              " points the header declares (truncated or malformed data)";
    return false;
  }
  if (static_cast<std::uint64_t>(blob.row_step) < width * blob.point_step ||
      (height - 1) * blob.row_step + width * blob.point_step > blob.data.size()) {
    problem = "the point data is smaller than width x height points";
    return false;
  }
  // The ascii float32 positions and normals beyond float's range: NaN in place of
  // what PCL's cast made of them, and counted.
  const auto isRead = [&](const pcl::PCLPointField* field) {
    return std::find(std::begin(position), std::end(position), field) !=
               std::end(position) ||
           (with_normals &&
            std::find(std::begin(normal), std::end(normal), field) != std::end(normal));
  };
  for (const PcdOutOfRange& value : out_of_range) {
    if (value.field >= blob.fields.size() || value.point >= width * height ||
        !isRead(&blob.fields[value.field]))
      continue;
    const pcl::PCLPointField& field = blob.fields[value.field];
    const std::uint64_t offset =
        value.point * blob.point_step + field.offset + 4 * value.element;
    if (field.datatype != pcl::PCLPointField::FLOAT32 || value.element >= field.count ||
        offset + 4 > blob.data.size())
      continue;
    std::memcpy(blob.data.data() + offset, &kNaN, sizeof(kNaN));
    ++data.out_of_range_values;
  }
  const pcl::PCLPointField* colour = findColourField(blob);
  data.positions.reserve(static_cast<std::size_t>(width * height));
  if (with_normals)
    data.normals.reserve(static_cast<std::size_t>(width * height));
  if (colour)
    data.colours.reserve(static_cast<std::size_t>(width * height));
  bool normals_finite = true;
  for (std::uint64_t row = 0; row < height; ++row)
    for (std::uint64_t column = 0; column < width; ++column) {
      const std::uint8_t* point =
          blob.data.data() + row * blob.row_step + column * blob.point_step;
      const double xyz[3] = {readField(point, *position[0]),
                             readField(point, *position[1]),
                             readField(point, *position[2])};
      data.positions.push_back(detail::narrowToFloat3(xyz, data.out_of_range_values));
      if (with_normals) {
        const double components[3] = {readField(point, *normal[0]),
                                      readField(point, *normal[1]),
                                      readField(point, *normal[2])};
        const detail::Vector3f value =
            detail::narrowToFloat3(components, data.out_of_range_values);
        normals_finite = normals_finite && std::isfinite(value[0]) &&
                         std::isfinite(value[1]) && std::isfinite(value[2]);
        data.normals.push_back(value);
      }
      if (colour) {
        // PCL packs rgb as 0x00RRGGBB (rgba: alpha on top) in a float or uint32.
        std::uint32_t packed = 0;
        std::memcpy(&packed, point + colour->offset, sizeof(packed));
        data.colours.push_back({static_cast<std::uint8_t>((packed >> 16) & 0xffu),
                                static_cast<std::uint8_t>((packed >> 8) & 0xffu),
                                static_cast<std::uint8_t>(packed & 0xffu)});
      }
    }
  data.has_normals = with_normals && normals_finite;
  data.has_colours = colour != nullptr;
  width_out = blob.width;
  height_out = blob.height;
  return true;
}

} // namespace

const pcl::PCLPointField*
findColourField(const pcl::PCLPointCloud2& blob)
{
  for (const pcl::PCLPointField& field : blob.fields)
    if ((field.name == "rgb" || field.name == "rgba") && field.count == 1 &&
        (field.datatype == pcl::PCLPointField::FLOAT32 ||
         field.datatype == pcl::PCLPointField::UINT32) &&
        static_cast<std::size_t>(field.offset) + 4 <= blob.point_step)
      return &field;
  return nullptr;
}

std::string
fileExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  });
  return extension;
}

bool
loadPointCloud(const std::string& path,
               pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
               PointFields& fields,
               std::string& error)
{
  const std::string extension = fileExtension(path);
  detail::MeshData data;
  std::uint32_t width = 0, height = 1;
  std::string problem;
  bool ok = false;
  // Allocation is bounded by the file's size, but a big file may still not fit.
  try {
    if (extension == ".pcd")
      ok = loadPcd(path, data, width, height, problem);
    else if (extension == ".ply")
      ok = loadPly(path, data, problem);
    else if (extension == ".xyz" || extension == ".txt")
      ok = loadXyz(path, data, problem);
    else if (extension == ".obj")
      ok = loadObj(path, data, problem);
    else
      problem = "unknown point cloud extension '" + extension +
                "' (use .pcd, .ply, .xyz, .txt or .obj)";
  }
  catch (const std::exception& exception) {
    problem = std::string("reading failed: ") + exception.what();
    ok = false;
  }
  if (ok && data.positions.empty()) {
    problem = "the file contains no points";
    ok = false;
  }
  if (!ok) {
    error = path + ": " + problem;
    return false;
  }
  fillCloud(data, cloud);
  // Keep an organized cloud organized.
  if (extension == ".pcd") {
    cloud.width = width;
    cloud.height = height;
  }
  fields.normals = data.has_normals;
  fields.colours = data.has_colours;
  fields.out_of_range_values = data.out_of_range_values;
  return true;
}

bool
loadPointCloud(const std::string& path,
               pcl::PointCloud<pcl::PointNormal>& cloud,
               PointFields& fields,
               std::string& error)
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> full;
  if (!loadPointCloud(path, full, fields, error))
    return false;
  pcl::copyPointCloud(full, cloud);
  return true;
}

void
warnOutOfRangeValues(const std::string& path,
                     std::size_t count,
                     const char* consequence)
{
  if (count > 0)
    std::fprintf(stderr,
                 "warning: %s: %zu value%s out of float range (|v| > 3.4e38) read as "
                 "NaN: %s\n",
                 path.c_str(),
                 count,
                 count == 1 ? "" : "s",
                 consequence);
}

bool
savePointCloudXYZ(const std::string& path,
                  const pcl::PointCloud<pcl::PointNormal>& cloud,
                  bool with_normals,
                  std::string& error)
{
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = path + ": cannot open the file for writing: " + std::strerror(errno);
    return false;
  }
  // Lines are formatted into a buffer written in large pieces.
  std::string buffer;
  constexpr std::size_t kFlushSize = 1 << 20;
  char line[256];
  for (const pcl::PointNormal& point : cloud) {
    const int length =
        with_normals
            ? std::snprintf(line,
                            sizeof(line),
                            "%.9g %.9g %.9g %.9g %.9g %.9g\n",
                            point.x,
                            point.y,
                            point.z,
                            point.normal_x,
                            point.normal_y,
                            point.normal_z)
            : std::snprintf(
                  line, sizeof(line), "%.9g %.9g %.9g\n", point.x, point.y, point.z);
    buffer.append(line, static_cast<std::size_t>(std::max(length, 0)));
    if (buffer.size() >= kFlushSize) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
      if (!out)
        break;
    }
  }
  if (out)
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  out.close();
  if (!out) {
    error = path + ": writing the file failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

} // namespace samples
} // namespace pcl_ufm
