// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <pcl/PolygonMesh.h>

#include <string>

namespace pcl_ufm {
namespace samples {

/** Writes \a mesh by the extension of \a path: .ply (binary), .obj, .vtk (legacy), .stl
 * (binary), .off. Coordinates keep full float precision. Returns false with a readable
 * \a error on an unknown extension or a failed write (every writer's result checked). */
bool
saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error);

/** Reads a triangle mesh from .ply, .obj, .off, .vtk or .stl into \a mesh (cloud with
 * x y z). Returns false with a readable \a error. */
bool
loadMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string& error);

} // namespace samples
} // namespace pcl_ufm
