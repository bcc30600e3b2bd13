// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/mesh_io.h"

#include <pcl/io/obj_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_io.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "support/ply_reader.h"
#include "support/point_cloud_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pcl_ufm {
namespace samples {

namespace {

using detail::MeshData;
using detail::parseInteger;
using detail::Triangle;
using detail::Vector3f;

// ---------------------------------------------------------------------------------
// Reading

std::string
lineContext(std::size_t line_number)
{
  return "line " + std::to_string(line_number) + ": ";
}

/** Wavefront OBJ: `v x y z` and `f a b c ...` with a, a/t, a//n or a/t/n corners,
 * 1-based or negative (relative to the last vertex); other statements are ignored. */
bool
readObj(std::string_view contents, MeshData& data, std::string& problem)
{
  detail::LineCursor lines(contents);
  std::string_view line;
  std::vector<std::string_view> tokens;
  std::vector<std::int64_t> corners;
  while (lines.next(line)) {
    detail::splitWhitespace(line, tokens);
    detail::dropComment(tokens);
    if (tokens.empty())
      continue;
    if (tokens[0] == "v") {
      double position[3] = {0.0, 0.0, 0.0};
      if (tokens.size() < 4) {
        problem = lineContext(lines.lineNumber()) + "a vertex needs x, y and z";
        return false;
      }
      for (std::size_t k = 0; k < 3; ++k)
        if (!detail::parseReal(tokens[k + 1], position[k])) {
          problem = lineContext(lines.lineNumber()) + detail::quoted(tokens[k + 1]) +
                    " is not a number";
          return false;
        }
      data.positions.push_back({static_cast<float>(position[0]),
                                static_cast<float>(position[1]),
                                static_cast<float>(position[2])});
    }
    else if (tokens[0] == "f") {
      corners.clear();
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        const std::string_view vertex_part = tokens[i].substr(0, tokens[i].find('/'));
        std::int64_t index = 0;
        if (!parseInteger(vertex_part, index) || index == 0) {
          problem = lineContext(lines.lineNumber()) + "bad face corner " +
                    detail::quoted(tokens[i]) + " (1-based or negative indices)";
          return false;
        }
        // Negative indices count back from the last vertex read so far.
        const auto vertex_count = static_cast<std::int64_t>(data.positions.size());
        const std::int64_t zero_based = index > 0 ? index - 1 : vertex_count + index;
        if (zero_based < 0) {
          problem = lineContext(lines.lineNumber()) + "relative index " +
                    std::to_string(index) + " reaches before the first vertex";
          return false;
        }
        corners.push_back(zero_based);
      }
      if (!detail::appendPolygonFan(corners, data.triangles, problem)) {
        problem = lineContext(lines.lineNumber()) + problem;
        return false;
      }
    }
  }
  return true;
}

/** Object File Format: `OFF`, `V F E`, V vertex lines, F face lines `k i0 ... ik-1`
 * (colours and other trailing values ignored). */
bool
readOff(std::string_view contents, MeshData& data, std::string& problem)
{
  detail::LineCursor lines(contents);
  std::vector<std::string_view> tokens;
  // The next line with something on it other than a comment.
  const auto nextTokens = [&]() {
    std::string_view line;
    while (lines.next(line)) {
      detail::splitWhitespace(line, tokens);
      detail::dropComment(tokens);
      if (!tokens.empty())
        return true;
    }
    return false;
  };
  if (!nextTokens()) {
    problem = "empty file (expected an 'OFF' header)";
    return false;
  }
  // Prefixes ST, C, N only add values after x y z; 4 and n change the dimension.
  const std::string_view keyword = tokens[0];
  const bool is_off_keyword =
      keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF" &&
      keyword.substr(0, keyword.size() - 3).find_first_not_of("STCN") ==
          std::string_view::npos;
  if (!is_off_keyword) {
    problem = "not an OFF file (it does not start with 'OFF'; 4OFF and nOFF are not "
              "supported)";
    return false;
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY") {
    problem = "binary OFF files are not supported";
    return false;
  }
  tokens.erase(tokens.begin());
  if (tokens.empty() && !nextTokens()) {
    problem = "the file ends before the vertex and face counts";
    return false;
  }
  std::int64_t vertex_count = 0, face_count = 0;
  if (tokens.size() < 2 || !parseInteger(tokens[0], vertex_count) ||
      !parseInteger(tokens[1], face_count) || vertex_count < 0 || face_count < 0) {
    problem = lineContext(lines.lineNumber()) + "expected the counts 'V F [E]'";
    return false;
  }
  if (vertex_count > std::numeric_limits<std::int32_t>::max()) {
    problem = "too many vertices declared (" + std::to_string(vertex_count) + ")";
    return false;
  }
  // A vertex line takes at least 6 bytes ("0 0 0\n"): reserve only what can be there.
  data.positions.reserve(
      std::min(static_cast<std::size_t>(vertex_count), lines.remainingBytes() / 6));
  for (std::int64_t v = 0; v < vertex_count; ++v) {
    if (!nextTokens()) {
      problem = "the file ends after " + std::to_string(v) + " of " +
                std::to_string(vertex_count) + " vertices";
      return false;
    }
    double position[3] = {0.0, 0.0, 0.0};
    if (tokens.size() < 3) {
      problem = lineContext(lines.lineNumber()) + "a vertex needs x, y and z";
      return false;
    }
    for (std::size_t k = 0; k < 3; ++k)
      if (!detail::parseReal(tokens[k], position[k])) {
        problem = lineContext(lines.lineNumber()) + detail::quoted(tokens[k]) +
                  " is not a number";
        return false;
      }
    data.positions.push_back({static_cast<float>(position[0]),
                              static_cast<float>(position[1]),
                              static_cast<float>(position[2])});
  }
  std::vector<std::int64_t> corners;
  for (std::int64_t f = 0; f < face_count; ++f) {
    if (!nextTokens()) {
      problem = "the file ends after " + std::to_string(f) + " of " +
                std::to_string(face_count) + " faces";
      return false;
    }
    std::int64_t corner_count = 0;
    if (!parseInteger(tokens[0], corner_count) || corner_count < 0 ||
        static_cast<std::uint64_t>(corner_count) + 1 > tokens.size()) {
      problem = lineContext(lines.lineNumber()) +
                "expected a face 'k i0 ... ik-1' with k indices";
      return false;
    }
    corners.resize(static_cast<std::size_t>(corner_count));
    for (std::size_t k = 0; k < corners.size(); ++k)
      if (!parseInteger(tokens[k + 1], corners[k]) || corners[k] < 0 ||
          corners[k] >= vertex_count) {
        problem = lineContext(lines.lineNumber()) + "vertex index " +
                  detail::quoted(tokens[k + 1]) + " is not in 0.." +
                  std::to_string(vertex_count - 1);
        return false;
      }
    if (!detail::appendPolygonFan(corners, data.triangles, problem)) {
      problem = lineContext(lines.lineNumber()) + problem;
      return false;
    }
  }
  return true;
}

std::uint32_t
littleEndianWord(const char* bytes)
{
  const auto* b = reinterpret_cast<const unsigned char*>(bytes);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) |
         (static_cast<std::uint32_t>(b[3]) << 24);
}

float
littleEndianFloat(const char* bytes)
{
  const std::uint32_t word = littleEndianWord(bytes);
  float value = 0.0f;
  std::memcpy(&value, &word, sizeof(value));
  return value;
}

/** Gives each distinct coordinate triple one index, so that STL's separate triangles
 * become an indexed mesh. Exact comparison of the float bits (-0 taken as +0). */
class VertexMerger {
public:
  explicit VertexMerger(MeshData& data) : data_(data) {}

  std::uint32_t
  indexOf(Vector3f position)
  {
    Key key;
    for (std::size_t k = 0; k < 3; ++k) {
      const float value = position[k] + 0.0f; // -0 becomes +0
      std::memcpy(&key[k], &value, sizeof(value));
    }
    const auto inserted =
        index_of_.emplace(key, static_cast<std::uint32_t>(data_.positions.size()));
    if (inserted.second)
      data_.positions.push_back(position);
    return inserted.first->second;
  }

private:
  using Key = std::array<std::uint32_t, 3>;

  struct KeyHash {
    std::size_t
    operator()(const Key& key) const
    {
      std::uint64_t hash = 1469598103934665603ull;
      for (const std::uint32_t word : key)
        hash = (hash ^ word) * 1099511628211ull;
      return static_cast<std::size_t>(hash ^ (hash >> 29));
    }
  };

  MeshData& data_;
  std::unordered_map<Key, std::uint32_t, KeyHash> index_of_;
};

bool
readBinaryStl(std::string_view contents, MeshData& data, std::string& problem)
{
  const std::uint64_t triangle_count = littleEndianWord(contents.data() + 80);
  if (84 + 50 * triangle_count > contents.size()) {
    problem = "the binary STL header declares " + std::to_string(triangle_count) +
              " triangles (" + std::to_string(84 + 50 * triangle_count) +
              " bytes) but the file has " + std::to_string(contents.size()) +
              " bytes (truncated or corrupt file)";
    return false;
  }
  VertexMerger merger(data);
  data.triangles.reserve(static_cast<std::size_t>(triangle_count));
  for (std::uint64_t t = 0; t < triangle_count; ++t) {
    // 12 bytes of normal, 3 x 12 bytes of corners, 2 bytes of attributes.
    const char* record = contents.data() + 84 + 50 * t;
    Triangle triangle;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const char* xyz = record + 12 + 12 * corner;
      triangle[corner] = merger.indexOf({littleEndianFloat(xyz),
                                         littleEndianFloat(xyz + 4),
                                         littleEndianFloat(xyz + 8)});
    }
    data.triangles.push_back(triangle);
  }
  return true;
}

bool
readAsciiStl(std::string_view contents, MeshData& data, std::string& problem)
{
  detail::TokenCursor tokens(contents);
  VertexMerger merger(data);
  std::vector<std::int64_t> corners;
  bool in_facet = false;
  std::string_view token;
  const auto expect = [&](std::string_view wanted) {
    std::string_view found;
    if (tokens.next(found) && found == wanted)
      return true;
    problem =
        lineContext(tokens.lineNumber()) + "expected '" + std::string(wanted) + "'";
    return false;
  };
  while (tokens.next(token)) {
    if (token == "solid" || token == "endsolid") {
      tokens.skipRestOfLine(); // the solid's name
    }
    else if (token == "facet") {
      if (in_facet) {
        problem = lineContext(tokens.lineNumber()) + "'facet' inside a facet";
        return false;
      }
      if (!expect("normal"))
        return false;
      for (std::size_t k = 0; k < 3; ++k) {
        double ignored = 0.0;
        if (!tokens.next(token) || !detail::parseReal(token, ignored)) {
          problem = lineContext(tokens.lineNumber()) + "bad facet normal";
          return false;
        }
      }
      in_facet = true;
      corners.clear();
    }
    else if (token == "outer") {
      if (!expect("loop"))
        return false;
    }
    else if (token == "vertex") {
      double position[3] = {0.0, 0.0, 0.0};
      for (std::size_t k = 0; k < 3; ++k)
        if (!tokens.next(token) || !detail::parseReal(token, position[k])) {
          problem = lineContext(tokens.lineNumber()) + "a vertex needs x, y and z";
          return false;
        }
      if (!in_facet) {
        problem = lineContext(tokens.lineNumber()) + "'vertex' outside a facet";
        return false;
      }
      corners.push_back(merger.indexOf({static_cast<float>(position[0]),
                                        static_cast<float>(position[1]),
                                        static_cast<float>(position[2])}));
    }
    else if (token == "endloop") {
    }
    else if (token == "endfacet") {
      if (!in_facet || !detail::appendPolygonFan(corners, data.triangles, problem)) {
        problem = lineContext(tokens.lineNumber()) +
                  (in_facet ? problem : std::string("'endfacet' without 'facet'"));
        return false;
      }
      in_facet = false;
    }
    else {
      problem = lineContext(tokens.lineNumber()) + "unexpected " +
                detail::quoted(token) + " in an ASCII STL file";
      return false;
    }
  }
  if (in_facet) {
    problem = "the file ends inside a facet (truncated file)";
    return false;
  }
  return true;
}

bool
readStl(std::string_view contents, MeshData& data, std::string& problem)
{
  // Binary files may start with "solid" too: a size matching the declared triangle
  // count decides first.
  const bool binary_size_matches =
      contents.size() >= 84 &&
      84 + 50 * static_cast<std::uint64_t>(littleEndianWord(contents.data() + 80)) ==
          contents.size();
  const std::size_t first = contents.find_first_not_of(" \t\r\n");
  const bool starts_with_solid =
      first != std::string_view::npos && contents.substr(first, 5) == "solid";
  if (binary_size_matches || (!starts_with_solid && contents.size() >= 84))
    return readBinaryStl(contents, data, problem);
  if (starts_with_solid)
    return readAsciiStl(contents, data, problem);
  problem = "neither ASCII STL (no 'solid') nor binary STL (shorter than 84 bytes)";
  return false;
}

/** Reads \a count integers of a legacy VTK cell list. */
bool
readVtkIntegers(detail::TokenCursor& tokens,
                std::uint64_t count,
                std::vector<std::int64_t>& values,
                std::string& problem)
{
  // Each value takes at least 2 bytes: check before allocating.
  if (count > (tokens.remainingBytes() + 1) / 2) {
    problem = lineContext(tokens.lineNumber()) + "declares " + std::to_string(count) +
              " values but only " + std::to_string(tokens.remainingBytes()) +
              " bytes remain (truncated or corrupt file)";
    return false;
  }
  values.resize(static_cast<std::size_t>(count));
  std::string_view token;
  for (std::int64_t& value : values) {
    if (!tokens.next(token)) {
      problem = "the file ends early (truncated file)";
      return false;
    }
    if (!parseInteger(token, value)) {
      problem = lineContext(tokens.lineNumber()) + detail::quoted(token) +
                " is not an integer";
      return false;
    }
  }
  return true;
}

/** A cell section (VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS) in the classic layout
 * `n size` + n cells `k i0 ...`, or in the 5.x layout with OFFSETS and CONNECTIVITY.
 * Cells are appended to \a cells as [begin, end) ranges into \a connectivity. */
bool
readVtkCells(detail::TokenCursor& tokens,
             std::vector<std::int64_t>& connectivity,
             std::vector<std::pair<std::size_t, std::size_t>>& cells,
             std::string& problem)
{
  std::string_view token;
  std::int64_t first_count = 0, second_count = 0;
  if (!tokens.next(token) || !parseInteger(token, first_count) || first_count < 0 ||
      !tokens.next(token) || !parseInteger(token, second_count) || second_count < 0) {
    problem =
        lineContext(tokens.lineNumber()) + "expected two counts after the keyword";
    return false;
  }
  std::vector<std::int64_t> values;
  cells.clear();
  if (tokens.peek(token) && token == "OFFSETS") {
    // 5.x: first_count offsets (cells + 1), second_count connectivity entries.
    tokens.next(token);
    tokens.next(token); // the offsets' type
    std::vector<std::int64_t> offsets;
    if (!readVtkIntegers(
            tokens, static_cast<std::uint64_t>(first_count), offsets, problem))
      return false;
    if (!tokens.next(token) || token != "CONNECTIVITY") {
      problem = lineContext(tokens.lineNumber()) + "expected CONNECTIVITY";
      return false;
    }
    tokens.next(token); // the connectivity's type
    if (!readVtkIntegers(
            tokens, static_cast<std::uint64_t>(second_count), connectivity, problem))
      return false;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
      if (offsets[i] < 0 || offsets[i] > offsets[i + 1] ||
          offsets[i + 1] > second_count) {
        problem = "cell offsets are not increasing within the connectivity";
        return false;
      }
      cells.emplace_back(static_cast<std::size_t>(offsets[i]),
                         static_cast<std::size_t>(offsets[i + 1]));
    }
    return true;
  }
  // Classic: second_count integers in all, each cell its size and its indices.
  if (!readVtkIntegers(
          tokens, static_cast<std::uint64_t>(second_count), values, problem))
    return false;
  std::size_t position = 0;
  for (std::int64_t cell = 0; cell < first_count; ++cell) {
    if (position >= values.size() || values[position] < 0 ||
        static_cast<std::uint64_t>(values[position]) > values.size() - position - 1) {
      problem = "cell " + std::to_string(cell) +
                " does not fit in the declared size of the cell list";
      return false;
    }
    const auto size = static_cast<std::size_t>(values[position]);
    cells.emplace_back(position + 1, position + 1 + size);
    position += 1 + size;
  }
  if (position != values.size()) {
    problem = "the cell list size does not match its cells";
    return false;
  }
  connectivity.swap(values);
  return true;
}

/** Legacy ASCII VTK POLYDATA: POINTS, and POLYGONS / TRIANGLE_STRIPS as triangles;
 * VERTICES and LINES are skipped; attributes (POINT_DATA, CELL_DATA) end reading. */
bool
readVtk(std::string_view contents, MeshData& data, std::string& problem)
{
  detail::LineCursor lines(contents);
  std::string_view line;
  if (!lines.next(line) || line.substr(0, 14) != "# vtk DataFile") {
    problem = "not a legacy VTK file (no '# vtk DataFile' first line)";
    return false;
  }
  lines.next(line); // title
  std::vector<std::string_view> words;
  if (!lines.next(line) || (detail::splitWhitespace(line, words), words.empty()) ||
      (words[0] != "ASCII" && words[0] != "ascii")) {
    problem = words.size() == 1 && (words[0] == "BINARY" || words[0] == "binary")
                  ? "binary legacy VTK files are not supported (save as ASCII)"
                  : "line 3: expected ASCII";
    return false;
  }
  const std::size_t header_bytes = contents.size() - lines.remainingBytes();
  detail::TokenCursor tokens(contents.substr(header_bytes), 4);
  std::string_view token;
  if (!tokens.next(token) || token != "DATASET" || !tokens.next(token) ||
      token != "POLYDATA") {
    problem = lineContext(tokens.lineNumber()) +
              "expected 'DATASET POLYDATA' (other datasets are not supported)";
    return false;
  }
  bool points_read = false;
  std::vector<std::int64_t> connectivity, corners;
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  while (tokens.next(token)) {
    std::string keyword(token);
    std::transform(keyword.begin(), keyword.end(), keyword.begin(), [](char c) {
      return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    });
    if (keyword == "POINTS" && !points_read) {
      std::int64_t count = 0;
      if (!tokens.next(token) || !parseInteger(token, count) || count < 0 ||
          !tokens.next(token)) {
        problem = lineContext(tokens.lineNumber()) + "expected 'POINTS <n> <type>'";
        return false;
      }
      // Three values of at least 2 bytes each per point.
      if (static_cast<std::uint64_t>(count) > (tokens.remainingBytes() + 1) / 6) {
        problem = lineContext(tokens.lineNumber()) + "declares " +
                  std::to_string(count) + " points but only " +
                  std::to_string(tokens.remainingBytes()) +
                  " bytes remain (truncated or corrupt file)";
        return false;
      }
      data.positions.reserve(static_cast<std::size_t>(count));
      for (std::int64_t p = 0; p < count; ++p) {
        double position[3] = {0.0, 0.0, 0.0};
        for (std::size_t k = 0; k < 3; ++k)
          if (!tokens.next(token) || !detail::parseReal(token, position[k])) {
            problem = lineContext(tokens.lineNumber()) + "point " + std::to_string(p) +
                      ": expected three numbers";
            return false;
          }
        data.positions.push_back({static_cast<float>(position[0]),
                                  static_cast<float>(position[1]),
                                  static_cast<float>(position[2])});
      }
      points_read = true;
    }
    else if (keyword == "METADATA") {
      tokens.skipPastBlankLine();
    }
    else if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" ||
             keyword == "TRIANGLE_STRIPS") {
      if (!readVtkCells(tokens, connectivity, cells, problem)) {
        problem = keyword + ": " + problem;
        return false;
      }
      if (keyword == "VERTICES" || keyword == "LINES")
        continue;
      for (const auto& cell : cells) {
        corners.assign(connectivity.begin() + static_cast<std::ptrdiff_t>(cell.first),
                       connectivity.begin() + static_cast<std::ptrdiff_t>(cell.second));
        // VTK strips have no -1 restart marker: any negative index is an error.
        const bool negative_corner = std::any_of(
            corners.begin(), corners.end(), [](std::int64_t i) { return i < 0; });
        if (negative_corner)
          problem = "negative vertex index";
        const bool ok =
            !negative_corner &&
            (keyword == "POLYGONS"
                 ? detail::appendPolygonFan(corners, data.triangles, problem)
                 : detail::appendTriangleStrip(corners, data.triangles, problem));
        if (!ok) {
          problem = keyword + ": " + problem;
          return false;
        }
      }
    }
    else if (keyword == "POINT_DATA" || keyword == "CELL_DATA") {
      break;
    }
    else if (keyword == "FIELD") {
      // FIELD <name> <arrays>, each `<name> <components> <tuples> <type>` + values.
      std::int64_t array_count = 0;
      if (!tokens.next(token) || !tokens.next(token) ||
          !parseInteger(token, array_count)) {
        problem = lineContext(tokens.lineNumber()) + "bad FIELD line";
        return false;
      }
      for (std::int64_t a = 0; a < array_count; ++a) {
        std::int64_t components = 0, tuples = 0;
        if (!tokens.next(token) || !tokens.next(token) ||
            !parseInteger(token, components) || !tokens.next(token) ||
            !parseInteger(token, tuples) || !tokens.next(token) || components < 0 ||
            tuples < 0 || components > (std::int64_t{1} << 31) ||
            tuples > (std::int64_t{1} << 31)) {
          problem = lineContext(tokens.lineNumber()) + "bad FIELD array";
          return false;
        }
        const auto value_count = static_cast<std::uint64_t>(components * tuples);
        if (value_count > (tokens.remainingBytes() + 1) / 2) {
          problem =
              lineContext(tokens.lineNumber()) + "FIELD array larger than the file";
          return false;
        }
        for (std::uint64_t v = 0; v < value_count; ++v)
          tokens.next(token);
        if (tokens.peek(token) && token == "METADATA") {
          tokens.next(token);
          tokens.skipPastBlankLine();
        }
      }
    }
    else {
      problem =
          lineContext(tokens.lineNumber()) + "unexpected " + detail::quoted(token);
      return false;
    }
  }
  if (!points_read) {
    problem = "the VTK file has no POINTS";
    return false;
  }
  return true;
}

void
toPolygonMesh(const MeshData& data, pcl::PolygonMesh& mesh)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  vertices.resize(data.positions.size());
  bool dense = true;
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    const Vector3f& position = data.positions[i];
    vertices[i] = pcl::PointXYZ(position[0], position[1], position[2]);
    dense = dense && std::isfinite(position[0]) && std::isfinite(position[1]) &&
            std::isfinite(position[2]);
  }
  vertices.width = static_cast<std::uint32_t>(vertices.size());
  vertices.height = 1;
  vertices.is_dense = dense;
  mesh = pcl::PolygonMesh();
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.polygons.resize(data.triangles.size());
  for (std::size_t t = 0; t < data.triangles.size(); ++t) {
    const Triangle& triangle = data.triangles[t];
    mesh.polygons[t].vertices.assign(triangle.begin(), triangle.end());
  }
}

// ---------------------------------------------------------------------------------
// Writing

/** The mesh's vertex positions; checks the fields and the data size first because
 * pcl::fromPCLPointCloud2 trusts both. */
bool
meshVertices(const pcl::PolygonMesh& mesh,
             pcl::PointCloud<pcl::PointXYZ>& vertices,
             std::string& problem)
{
  const pcl::PCLPointCloud2& blob = mesh.cloud;
  const std::uint64_t width = blob.width, height = blob.height;
  if (width * height == 0) {
    problem = "the mesh has no vertices";
    return false;
  }
  for (const char* name : {"x", "y", "z"}) {
    const auto field =
        std::find_if(blob.fields.begin(),
                     blob.fields.end(),
                     [name](const pcl::PCLPointField& f) { return f.name == name; });
    if (field == blob.fields.end() || field->datatype != pcl::PCLPointField::FLOAT32 ||
        field->count != 1 || field->offset + 4u > blob.point_step) {
      problem = std::string("the mesh's cloud has no float32 '") + name + "' field";
      return false;
    }
  }
  if (static_cast<std::uint64_t>(blob.row_step) < width * blob.point_step ||
      (height - 1) * blob.row_step + width * blob.point_step > blob.data.size()) {
    problem = "the mesh's cloud data is smaller than its width x height points";
    return false;
  }
  pcl::fromPCLPointCloud2(blob, vertices);
  return true;
}

bool
checkPolygons(const pcl::PolygonMesh& mesh,
              std::size_t vertex_count,
              std::string& problem)
{
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    const auto& corners = mesh.polygons[p].vertices;
    if (corners.size() < 3) {
      problem = "polygon " + std::to_string(p) + " has only " +
                std::to_string(corners.size()) + " vertices";
      return false;
    }
    for (const auto corner : corners)
      if (corner < 0 || static_cast<std::size_t>(corner) >= vertex_count) {
        problem = "polygon " + std::to_string(p) + " refers to vertex " +
                  std::to_string(corner) + " but the mesh has " +
                  std::to_string(vertex_count) + " vertices";
        return false;
      }
  }
  return true;
}

/** Opens the file for writing once to get a clear message (PCL's OBJ writer reports
 * success even when it cannot open the file). Leaves an empty file. */
bool
checkWritable(const std::string& path, std::string& problem)
{
  errno = 0;
  std::ofstream probe(path, std::ios::binary | std::ios::trunc);
  if (!probe) {
    problem = std::string("cannot open the file for writing: ") + std::strerror(errno);
    return false;
  }
  return true;
}

/** After a PCL writer: the file must exist and hold something. */
bool
checkWritten(const std::string& path,
             const char* writer,
             int result,
             std::string& problem)
{
  std::error_code size_error;
  const auto size = std::filesystem::file_size(path, size_error);
  if (result != 0 || size_error || size == 0) {
    problem =
        std::string(writer) + " failed (return code " + std::to_string(result) + ")";
    return false;
  }
  return true;
}

bool
writeBytes(const std::string& path, const std::string& bytes, std::string& problem)
{
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    problem = std::string("cannot open the file for writing: ") + std::strerror(errno);
    return false;
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    problem = std::string("writing the file failed: ") + std::strerror(errno);
    return false;
  }
  return true;
}

void
appendLittleEndian(std::string& bytes, std::uint32_t word)
{
  for (int shift = 0; shift < 32; shift += 8)
    bytes.push_back(static_cast<char>((word >> shift) & 0xffu));
}

void
appendLittleEndian(std::string& bytes, float value)
{
  std::uint32_t word = 0;
  std::memcpy(&word, &value, sizeof(word));
  appendLittleEndian(bytes, word);
}

/** Binary STL; polygons with more than 3 corners are fan-triangulated. */
bool
writeStl(const std::string& path,
         const pcl::PointCloud<pcl::PointXYZ>& vertices,
         const pcl::PolygonMesh& mesh,
         std::string& problem)
{
  std::uint64_t triangle_count = 0;
  for (const pcl::Vertices& polygon : mesh.polygons)
    triangle_count += polygon.vertices.size() - 2;
  if (triangle_count > std::numeric_limits<std::uint32_t>::max()) {
    problem = "too many triangles for STL";
    return false;
  }
  std::string bytes;
  bytes.reserve(84 + 50 * static_cast<std::size_t>(triangle_count));
  // Must not start with "solid", which would mark ASCII STL.
  std::string header = "binary STL written by pcl_ufm";
  header.resize(80, ' ');
  bytes += header;
  appendLittleEndian(bytes, static_cast<std::uint32_t>(triangle_count));
  for (const pcl::Vertices& polygon : mesh.polygons)
    for (std::size_t i = 1; i + 1 < polygon.vertices.size(); ++i) {
      // Indices were checked by checkPolygons().
      const auto at = [&](std::size_t k) {
        return &vertices[static_cast<std::size_t>(polygon.vertices[k])];
      };
      const pcl::PointXYZ* corner[3] = {at(0), at(i), at(i + 1)};
      const double u[3] = {double(corner[1]->x) - corner[0]->x,
                           double(corner[1]->y) - corner[0]->y,
                           double(corner[1]->z) - corner[0]->z};
      const double v[3] = {double(corner[2]->x) - corner[0]->x,
                           double(corner[2]->y) - corner[0]->y,
                           double(corner[2]->z) - corner[0]->z};
      double normal[3] = {u[1] * v[2] - u[2] * v[1],
                          u[2] * v[0] - u[0] * v[2],
                          u[0] * v[1] - u[1] * v[0]};
      const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] +
                                      normal[2] * normal[2]);
      for (double& component : normal)
        component = length > 0.0 && std::isfinite(length) ? component / length : 0.0;
      for (const double component : normal)
        appendLittleEndian(bytes, static_cast<float>(component));
      for (const pcl::PointXYZ* point : corner) {
        appendLittleEndian(bytes, point->x);
        appendLittleEndian(bytes, point->y);
        appendLittleEndian(bytes, point->z);
      }
      bytes.append(2, '\0'); // attribute byte count
    }
  return writeBytes(path, bytes, problem);
}

bool
writeOff(const std::string& path,
         const pcl::PointCloud<pcl::PointXYZ>& vertices,
         const pcl::PolygonMesh& mesh,
         std::string& problem)
{
  std::string text = "OFF\n" + std::to_string(vertices.size()) + " " +
                     std::to_string(mesh.polygons.size()) + " 0\n";
  char line[128];
  for (const pcl::PointXYZ& point : vertices) {
    const int length = std::snprintf(
        line, sizeof(line), "%.9g %.9g %.9g\n", point.x, point.y, point.z);
    text.append(line, static_cast<std::size_t>(std::max(length, 0)));
  }
  for (const pcl::Vertices& polygon : mesh.polygons) {
    text += std::to_string(polygon.vertices.size());
    for (const auto corner : polygon.vertices) {
      text += ' ';
      text += std::to_string(corner);
    }
    text += '\n';
  }
  return writeBytes(path, text, problem);
}

} // namespace

bool
saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error)
{
  const std::string extension = fileExtension(path);
  std::string problem;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  bool ok = false;
  if (extension != ".ply" && extension != ".obj" && extension != ".vtk" &&
      extension != ".stl" && extension != ".off")
    problem = "unknown mesh extension '" + extension +
              "' (use .ply, .obj, .vtk, .stl or .off)";
  else if (!meshVertices(mesh, vertices, problem) ||
           !checkPolygons(mesh, vertices.size(), problem))
    ok = false;
  else if (checkWritable(path, problem)) {
    // 9 significant digits keep float coordinates exact (PCL's default is 5).
    try {
      if (extension == ".stl")
        ok = writeStl(path, vertices, mesh, problem);
      else if (extension == ".off")
        ok = writeOff(path, vertices, mesh, problem);
      else if (extension == ".ply")
        ok = checkWritten(path,
                          "PCL's binary PLY writer",
                          pcl::io::savePLYFileBinary(path, mesh),
                          problem);
      else if (extension == ".obj")
        ok = checkWritten(
            path, "PCL's OBJ writer", pcl::io::saveOBJFile(path, mesh, 9), problem);
      else
        ok = checkWritten(
            path, "PCL's VTK writer", pcl::io::saveVTKFile(path, mesh, 9), problem);
    }
    catch (const std::exception& exception) {
      problem = std::string("writing failed: ") + exception.what();
      ok = false;
    }
  }
  if (!ok)
    error = path + ": " + problem;
  return ok;
}

bool
loadMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& error)
{
  const std::string extension = fileExtension(path);
  std::string contents, problem;
  MeshData data;
  bool ok = false;
  if (extension != ".ply" && extension != ".obj" && extension != ".off" &&
      extension != ".stl" && extension != ".vtk")
    problem = "unknown mesh extension '" + extension +
              "' (use .ply, .obj, .off, .stl or .vtk)";
  else {
    // Allocation is bounded by the file's size, but a big file may still not fit.
    try {
      if (detail::readFileContents(path, contents, problem)) {
        if (extension == ".ply")
          ok = detail::readPly(contents, true, data, problem);
        else if (extension == ".obj")
          ok = readObj(contents, data, problem);
        else if (extension == ".off")
          ok = readOff(contents, data, problem);
        else if (extension == ".stl")
          ok = readStl(contents, data, problem);
        else
          ok = readVtk(contents, data, problem);
        ok = ok && detail::checkTriangleIndices(data, problem);
        if (ok && data.positions.empty()) {
          problem = "the file contains no vertices";
          ok = false;
        }
        if (ok)
          toPolygonMesh(data, mesh);
      }
    }
    catch (const std::exception& exception) {
      problem = std::string("reading failed: ") + exception.what();
      ok = false;
    }
  }
  if (!ok)
    error = path + ": " + problem;
  return ok;
}

} // namespace samples
} // namespace pcl_ufm
