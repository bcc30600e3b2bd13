// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/png_writer.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace pcl_ufm {
namespace samples {

namespace {

void
appendBigEndian(std::string& bytes, std::uint32_t word)
{
  for (int shift = 24; shift >= 0; shift -= 8)
    bytes.push_back(static_cast<char>((word >> shift) & 0xffu));
}

/** Length, type, data, and the CRC-32 of type and data (PNG specification 5.3). */
void
appendChunk(std::string& png, const char* type, const std::string& data)
{
  appendBigEndian(png, static_cast<std::uint32_t>(data.size()));
  const std::string typed = std::string(type, 4) + data;
  png += typed;
  const uLong crc =
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(typed.data()),
            static_cast<uInt>(typed.size()));
  appendBigEndian(png, static_cast<std::uint32_t>(crc));
}

} // namespace

std::string
encodePng(int width, int height, const std::vector<std::uint8_t>& rgb)
{
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw std::invalid_argument("encodePng: the pixels do not match the size");
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  std::string filtered;
  filtered.reserve((row_bytes + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = rgb.data() + static_cast<std::size_t>(y) * row_bytes;
    filtered.push_back(2); // "up": the difference to the row above
    for (std::size_t i = 0; i < row_bytes; ++i)
      filtered.push_back(static_cast<char>(y == 0 ? row[i] : row[i] - row[i - row_bytes]));
  }
  uLongf compressed_size = compressBound(static_cast<uLong>(filtered.size()));
  std::string compressed(compressed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&compressed[0]),
                &compressed_size,
                reinterpret_cast<const Bytef*>(filtered.data()),
                static_cast<uLong>(filtered.size()),
                Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("encodePng: zlib failed");
  compressed.resize(compressed_size);

  std::string header;
  appendBigEndian(header, static_cast<std::uint32_t>(width));
  appendBigEndian(header, static_cast<std::uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5); // 8 bits, RGB, deflate, filters, no interlace
  std::string png("\x89PNG\r\n\x1a\n", 8);
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", compressed);
  appendChunk(png, "IEND", std::string());
  return png;
}

bool
writePng(const std::string& path,
         int width,
         int height,
         const std::vector<std::uint8_t>& rgb,
         std::string& problem)
{
  const std::string png = encodePng(width, height, rgb);
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    problem = path + ": cannot open the file for writing: " + std::strerror(errno);
    return false;
  }
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) {
    problem = path + ": writing the file failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

} // namespace samples
} // namespace pcl_ufm
