# SPDX-License-Identifier: GPL-3.0-or-later
# A downstream project: finds the installed pcl_ufm and links its one target.
cmake_minimum_required(VERSION 3.16)
project(pcl_ufm_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_ufm 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE pcl_ufm::pcl_ufm)
