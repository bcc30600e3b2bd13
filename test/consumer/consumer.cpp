// SPDX-License-Identifier: GPL-3.0-or-later
// Reconstructs the 8 corners of a slightly irregular box through the installed package.
#include <pcl_ufm/mesh_topology.h>
#include <pcl_ufm/umbrella_facet_matching.h>

#include <pcl/point_types.h>

#include <cstdio>

int
main()
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 8; ++i)
    cloud->push_back(pcl::PointXYZ(float(i & 1) + 0.01f * i,
                                   float((i >> 1) & 1) - 0.013f * i,
                                   float((i >> 2) & 1) + 0.007f * i * i));
  pcl::UmbrellaFacetMatching<pcl::PointXYZ> ufm;
  ufm.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  ufm.reconstruct(mesh);
  std::vector<pcl_ufm::Triangle> faces;
  for (const auto& polygon : mesh.polygons)
    faces.push_back({std::uint32_t(polygon.vertices[0]),
                     std::uint32_t(polygon.vertices[1]),
                     std::uint32_t(polygon.vertices[2])});
  const auto topology = pcl_ufm::computeMeshTopology(faces, cloud->size());
  std::printf("triangles: %zu\nwatertight: %s\n",
              faces.size(),
              topology.watertight ? "yes" : "no");
  return topology.watertight && faces.size() == 12 ? 0 : 1;
}
