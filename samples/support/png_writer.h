// SPDX-License-Identifier: GPL-3.0-or-later
// A minimal PNG writer (8-bit RGB, zlib-compressed): pictures without VTK or X11.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_ufm {
namespace samples {

/** Encodes \a rgb (width * height * 3 bytes, rows top to bottom) as PNG bytes: IHDR,
 * one IDAT (each row with the "up" filter, which suits shaded pictures), IEND. */
std::string
encodePng(int width, int height, const std::vector<std::uint8_t>& rgb);

/** encodePng into a file; false with \a problem when it cannot be written. */
bool
writePng(const std::string& path,
         int width,
         int height,
         const std::vector<std::uint8_t>& rgb,
         std::string& problem);

} // namespace samples
} // namespace pcl_ufm
