<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<package format="3">
  <name>pcl_ufm</name>
  <version>0.1.0</version>
  <description>
    Interpolating, watertight, manifold, self-intersection-free surface reconstruction of
    scanned point clouds by enhanced Umbrella Facet Matching (UFM), as a PCL
    MeshConstruction: pcl::UmbrellaFacetMatching&lt;PointT&gt;.
  </description>
  <maintainer email="pcl-ufm@example.org">pcl_ufm developers</maintainer>
  <license>GPL-3.0-or-later</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>libpcl-all-dev</depend>
  <depend>cgal</depend>
  <depend>eigen</depend>
  <depend>boost</depend>
  <depend>flann</depend>
  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
