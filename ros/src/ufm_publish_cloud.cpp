// SPDX-License-Identifier: GPL-3.0-or-later
// Publishes a point cloud file as sensor_msgs/PointCloud2 on "points" (latched), for
// trying ufm_node without a sensor: ufm_publish_cloud FILE [_frame_id:=map]
// [_period:=0]. Reads what ufm_reconstruct reads (.pcd, .ply with float or double
// coordinates, .xyz/.txt), which PCL's own readers do not all do (double PLY).
#include "support/point_cloud_io.h"

#include <pcl/common/io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <ros/ros.h>

#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstdio>
#include <string>
#include <vector>

int
main(int argc, char** argv)
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "ufm_publish_cloud");
  std::vector<std::string> arguments;
  ros::removeROSArgs(argc, argv, arguments);
  if (arguments.size() != 2 || arguments[1] == "-h" || arguments[1] == "--help") {
    std::fprintf(stderr,
                 "usage: %s FILE [_frame_id:=map] [_period:=0] [points:=TOPIC]\n"
                 "  publishes FILE (.pcd, .ply, .xyz, .txt) latched on 'points'; with\n"
                 "  _period:=S > 0 again every S seconds with a new stamp\n",
                 argv[0]);
    return arguments.size() == 2 ? 0 : 1;
  }

  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  std::string frame_id = "map";
  double period = 0.0;
  if ((private_node.hasParam("frame_id") &&
       !private_node.getParam("frame_id", frame_id)) ||
      (private_node.hasParam("period") && !private_node.getParam("period", period)) ||
      period < 0.0) {
    ROS_FATAL("~frame_id must be a string and ~period a number of seconds >= 0");
    return 1;
  }

  pcl::PointCloud<pcl::PointNormal> cloud;
  pcl_ufm::samples::PointFields fields;
  std::string error;
  if (!pcl_ufm::samples::loadPointCloud(arguments[1], cloud, fields, error)) {
    ROS_FATAL("%s", error.c_str());
    return 1;
  }
  pcl_ufm::samples::warnOutOfRangeValues(
      arguments[1], fields.out_of_range_values, "they are published as NaN");
  sensor_msgs::PointCloud2 message;
  if (fields.normals) {
    pcl::toROSMsg(cloud, message);
  }
  else {
    // NaN normal fields would only confuse a consumer.
    pcl::PointCloud<pcl::PointXYZ> points;
    pcl::copyPointCloud(cloud, points);
    pcl::toROSMsg(points, message);
  }
  message.header.frame_id = frame_id;

  // Latched: a node started later still gets the cloud.
  ros::Publisher publisher =
      node.advertise<sensor_msgs::PointCloud2>("points", 1, true);
  message.header.stamp = ros::Time::now();
  publisher.publish(message);
  ROS_INFO("published %zu points of %s on %s in frame '%s'",
           cloud.size(),
           arguments[1].c_str(),
           publisher.getTopic().c_str(),
           frame_id.c_str());
  if (period == 0.0) {
    ros::spin();
    return 0;
  }
  ros::Rate rate(1.0 / period);
  while (ros::ok()) {
    rate.sleep();
    message.header.stamp = ros::Time::now();
    publisher.publish(message);
  }
  return 0;
}
