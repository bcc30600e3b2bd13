<?xml version="1.0"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- ufm_node with every parameter as an argument, at the library's defaults:
     roslaunch pcl_ufm ufm.launch points:=/camera/depth/points close_holes:=false -->
<launch>
  <arg name="points" default="points" doc="sensor_msgs/PointCloud2 topic to mesh"/>
  <arg name="paper" default="false" doc="the paper's rules as the defaults below"/>
  <arg name="max_iterations" default="100" doc="cap on matching iterations, >= 0"/>
  <arg name="initial_candidates" default="gabriel" doc="gabriel or all"/>
  <arg name="schedule" default="coloured" doc="coloured or jacobi"/>
  <arg name="yield_to_neighbours" default="true"/>
  <arg name="geometric_index" default="true"/>
  <arg name="close_holes" default="true"/>
  <arg name="threads" default="0" doc="0: one per core"/>
  <arg name="memory_limit_mb" default="0" doc="0: what the machine has available"/>
  <arg name="progress_period" default="2" doc="seconds between progress lines, 0: none"/>
  <arg name="publish_marker" default="true" doc="also publish mesh_marker for RViz"/>

  <node pkg="pcl_ufm" type="ufm_node" name="ufm_node" output="screen">
    <param name="input_topic" type="str" value="$(arg points)"/>
    <param name="paper" type="bool" value="$(arg paper)"/>
    <param name="max_iterations" type="int" value="$(arg max_iterations)"/>
    <param name="initial_candidates" type="str" value="$(arg initial_candidates)"/>
    <param name="schedule" type="str" value="$(arg schedule)"/>
    <param name="yield_to_neighbours" type="bool" value="$(arg yield_to_neighbours)"/>
    <param name="geometric_index" type="bool" value="$(arg geometric_index)"/>
    <param name="close_holes" type="bool" value="$(arg close_holes)"/>
    <param name="threads" type="int" value="$(arg threads)"/>
    <param name="memory_limit_mb" type="double" value="$(arg memory_limit_mb)"/>
    <param name="progress_period" type="double" value="$(arg progress_period)"/>
    <param name="publish_marker" type="bool" value="$(arg publish_marker)"/>
  </node>
</launch>
