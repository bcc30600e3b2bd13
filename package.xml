<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<package format="3">
  <name>pcl_ufm</name>
  <version>0.1.0</version>
  <description>
    Interpolating, watertight, manifold, self-intersection-free surface reconstruction of
    scanned point clouds by enhanced Umbrella Facet Matching (UFM), as a PCL
    MeshConstruction: pcl::UmbrellaFacetMatching&lt;PointT&gt;; with ROS 1, the node
    ufm_node (sensor_msgs/PointCloud2 in, pcl_msgs/PolygonMesh and an RViz marker out).
  </description>
  <maintainer email="pcl-ufm@example.org">pcl_ufm developers</maintainer>
  <license>GPL-3.0-or-later</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>libpcl-all-dev</depend>
  <depend>cgal</depend>
  <depend>eigen</depend>
  <depend>boost</depend>
  <depend>flann</depend>
  <depend>tbb</depend>
  <test_depend>gtest</test_depend>

  <!-- The ROS 1 node (ros/). A plain CMake build skips it when these are missing
       (PCL_UFM_BUILD_ROS=AUTO), so they are conditional on ROS 1. -->
  <depend condition="$ROS_VERSION == 1">roscpp</depend>
  <depend condition="$ROS_VERSION == 1">sensor_msgs</depend>
  <depend condition="$ROS_VERSION == 1">pcl_msgs</depend>
  <depend condition="$ROS_VERSION == 1">pcl_conversions</depend>
  <depend condition="$ROS_VERSION == 1">visualization_msgs</depend>
  <exec_depend condition="$ROS_VERSION == 1">roslaunch</exec_depend>
  <!-- roscore, for the integration test -->
  <test_depend condition="$ROS_VERSION == 1">roslaunch</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
