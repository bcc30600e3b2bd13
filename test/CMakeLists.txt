# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests of the algorithm's parts include the private headers of src/; the public API
# tests only include/.
add_library(pcl_ufm_test_support STATIC test_support.cpp)
target_include_directories(pcl_ufm_test_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pcl_ufm_test_support PUBLIC pcl_ufm pcl_ufm_sample_support GTest::GTest)

set(PCL_UFM_TESTS
  test_umbrella_builder
  test_matching_indices
  test_triangle_table
  test_mesh_topology
  test_hole_closing
  test_orientation
  test_mesh_quality
  test_reconstruction_shapes
  test_pcl_contract
  test_bad_input
  test_determinism
  test_shared_data)
foreach(name ${PCL_UFM_TESTS})
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${PCL_UFM_WARNINGS})
  target_link_libraries(${name} PRIVATE pcl_ufm_test_support GTest::Main)
  target_compile_definitions(${name} PRIVATE
    PCL_UFM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The command-line tools: exit codes, messages and report keys.
add_test(NAME cli_tools
  COMMAND ${CMAKE_COMMAND} -E env
    UFM_RECONSTRUCT=$<TARGET_FILE:ufm_reconstruct>
    UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
    UFM_MESH_QUALITY=$<TARGET_FILE:ufm_mesh_quality>
    bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(cli_tools PROPERTIES TIMEOUT 600)
