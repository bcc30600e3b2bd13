# SPDX-License-Identifier: GPL-3.0-or-later
# The ROS 1 node (ROS package pcl_ufm, the same name as the library). Found through the
# catkin-generated CMake configs of the ROS packages, without catkin itself: a plain CMake
# build then keeps one build tree, one install layout and one package.xml.
set(PCL_UFM_ROS_PACKAGES roscpp sensor_msgs pcl_msgs visualization_msgs pcl_conversions)
set(PCL_UFM_ROS_MISSING "")
foreach(ros_package ${PCL_UFM_ROS_PACKAGES})
  find_package(${ros_package} QUIET NO_MODULE)
  if(NOT ${ros_package}_FOUND)
    # The later configs find_package the earlier ones REQUIRED: stop at the first gap.
    set(PCL_UFM_ROS_MISSING ${ros_package})
    break()
  endif()
endforeach()
if(PCL_UFM_ROS_MISSING)
  if(PCL_UFM_BUILD_ROS STREQUAL "ON")
    message(FATAL_ERROR "pcl_ufm: PCL_UFM_BUILD_ROS=ON but the ROS package "
      "${PCL_UFM_ROS_MISSING} was not found")
  endif()
  message(STATUS "pcl_ufm: ROS node not built (not found: ${PCL_UFM_ROS_MISSING})")
  return()
endif()
message(STATUS "pcl_ufm: building the ROS 1 node (roscpp ${roscpp_VERSION})")

# pcl_conversions_LIBRARIES names VTK, OpenNI and most of PCL: the node needs none of
# them (the conversions it uses are inline), so only the include directories are taken.
set(PCL_UFM_ROS_INCLUDE_DIRS
  ${roscpp_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS} ${pcl_msgs_INCLUDE_DIRS}
  ${visualization_msgs_INCLUDE_DIRS} ${pcl_conversions_INCLUDE_DIRS})

add_executable(ufm_node src/ufm_node.cpp)
target_compile_options(ufm_node PRIVATE ${PCL_UFM_WARNINGS})
target_include_directories(ufm_node SYSTEM PRIVATE ${PCL_UFM_ROS_INCLUDE_DIRS})
target_link_libraries(ufm_node PRIVATE pcl_ufm pcl_common ${roscpp_LIBRARIES})

# Where rosrun and roslaunch look for a package's executables (catkin's
# CATKIN_PACKAGE_BIN_DESTINATION); package.xml is installed to share/pcl_ufm already.
install(TARGETS ufm_node RUNTIME DESTINATION lib/pcl_ufm)
set_target_properties(ufm_node PROPERTIES
  INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY launch DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_ufm)
# catkin's workspace marker: rosrun and roslaunch look for executables in lib/<package>
# of the prefixes in CMAKE_PREFIX_PATH that have it (Debian's ROS always looks in /usr).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/catkin_workspace_marker "")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/catkin_workspace_marker
  DESTINATION . RENAME .catkin)

# A cloud file as a latched PointCloud2, to try the node without a sensor; it reads
# files through the samples' readers.
if(TARGET pcl_ufm_sample_support)
  add_executable(ufm_publish_cloud src/ufm_publish_cloud.cpp)
  target_compile_options(ufm_publish_cloud PRIVATE ${PCL_UFM_WARNINGS})
  target_include_directories(ufm_publish_cloud SYSTEM PRIVATE ${PCL_UFM_ROS_INCLUDE_DIRS})
  target_link_libraries(ufm_publish_cloud PRIVATE
    pcl_ufm_sample_support pcl_common ${roscpp_LIBRARIES})
  install(TARGETS ufm_publish_cloud RUNTIME DESTINATION lib/pcl_ufm)
  set_target_properties(ufm_publish_cloud PROPERTIES
    INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
endif()

if(NOT PCL_UFM_BUILD_TESTS)
  return()
endif()

# The integration test needs a real master and roslaunch (Debian package ros-core).
find_program(PCL_UFM_ROSCORE roscore)
find_program(PCL_UFM_ROSLAUNCH roslaunch)
if(NOT PCL_UFM_ROSCORE OR NOT PCL_UFM_ROSLAUNCH)
  if(PCL_UFM_BUILD_ROS STREQUAL "ON")
    message(FATAL_ERROR "pcl_ufm: PCL_UFM_BUILD_ROS=ON but roscore or roslaunch (Debian "
      "package ros-core) was not found: the node's integration test needs them")
  endif()
  message(WARNING "pcl_ufm: roscore or roslaunch not found: the ROS node's integration "
    "test is not registered (install ros-core)")
  return()
endif()

add_executable(ufm_ros_test_client test/ufm_ros_test_client.cpp)
target_compile_options(ufm_ros_test_client PRIVATE ${PCL_UFM_WARNINGS})
target_include_directories(ufm_ros_test_client SYSTEM PRIVATE
  ${PCL_UFM_ROS_INCLUDE_DIRS})
target_link_libraries(ufm_ros_test_client PRIVATE
  pcl_ufm pcl_ufm_sample_support ${roscpp_LIBRARIES})

add_test(NAME ros_node
  COMMAND ${CMAKE_COMMAND} -E env
    UFM_NODE=$<TARGET_FILE:ufm_node>
    UFM_ROS_TEST_CLIENT=$<TARGET_FILE:ufm_ros_test_client>
    UFM_PUBLISH_CLOUD=$<TARGET_FILE:ufm_publish_cloud>
    UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
    ROSCORE=${PCL_UFM_ROSCORE}
    ROSLAUNCH=${PCL_UFM_ROSLAUNCH}
    UFM_BUILD_DIR=${PROJECT_BINARY_DIR}
    CMAKE=${CMAKE_COMMAND}
    bash ${CMAKE_CURRENT_SOURCE_DIR}/test/test_ros_node.sh)
# The script bounds every step itself (under 6 minutes in all); this is the backstop.
set_tests_properties(ros_node PROPERTIES TIMEOUT 420)
