# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# The tests mirror the library's folders (docs/ARCHITECTURE.md): the tests of a stage's
# parts include the private headers of src/ (as "stage/part.h"); the tests of the public
# API (api/) only include/. Neither links the samples' support: generated shapes come
# from pcl_ufm_shapes. The tests of the samples' tools and file formats (samples/) do.
add_library(pcl_ufm_test_support STATIC helpers/test_support.cpp helpers/hull_mesh.cpp)
target_include_directories(pcl_ufm_test_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pcl_ufm_test_support PUBLIC pcl_ufm pcl_ufm_shapes GTest::GTest)

set(PCL_UFM_TESTS
  preparation/test_spatial_order
  delaunay/test_gabriel_test
  delaunay/test_triangle_table
  matching/test_nearest_neighbours
  matching/test_umbrella_builder
  matching/test_matching_indices
  matching/test_colour_classes
  matching/test_umbrella_matching
  closing/test_surface_points
  closing/volume/test_min_cut
  closing/volume/test_pocket_tunnels
  closing/exact/test_hole_closing
  closing/exact/test_patch_topology
  closing/repair/test_pinch_repair
  closing/repair/test_hole_capping
  closing/repair/test_polygon_cap
  closing/repair/test_web_repair
  mesh/test_mesh_topology
  mesh/test_mesh_quality
  mesh/test_mesh_fidelity
  mesh/test_orientation
  support/test_disjoint_sets
  api/test_reconstruction_shapes
  api/test_pcl_contract
  api/test_bad_input
  api/test_determinism
  api/test_progress_and_limits
  api/test_point_status
  samples/test_shared_data
  samples/test_formats
  samples/test_local_density_outlier_removal
  samples/test_render)
foreach(path ${PCL_UFM_TESTS})
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp)
  target_compile_options(${name} PRIVATE ${PCL_UFM_WARNINGS})
  target_link_libraries(${name} PRIVATE pcl_ufm_test_support GTest::Main)
  if(path MATCHES "^samples/")
    target_link_libraries(${name} PRIVATE pcl_ufm_sample_support)
  endif()
  # Some tests run the private headers' parallel loops (min_cut.h) themselves.
  if(OpenMP_CXX_FOUND)
    target_link_libraries(${name} PRIVATE OpenMP::OpenMP_CXX)
  endif()
  target_compile_definitions(${name} PRIVATE
    PCL_UFM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# test_render decodes the renderer's PNG with libpng.
find_package(PNG REQUIRED)
target_link_libraries(test_render PRIVATE PNG::PNG)

# The command-line tools: exit codes, messages and report keys; the benchmark's method
# runner too when it is built (-DPCL_UFM_BUILD_BENCHMARKS=ON).
set(cli_tools_environment
  UFM_RECONSTRUCT=$<TARGET_FILE:ufm_reconstruct>
  UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
  UFM_MESH_QUALITY=$<TARGET_FILE:ufm_mesh_quality>)
if(TARGET ufm_bench_method)
  list(APPEND cli_tools_environment UFM_BENCH_METHOD=$<TARGET_FILE:ufm_bench_method>)
endif()
add_test(NAME cli_tools
  COMMAND ${CMAKE_COMMAND} -E env ${cli_tools_environment}
    bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/test_cli.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(cli_tools PROPERTIES TIMEOUT 600)

# Issue 7: the generated bad-input corpus and output determinism (PLY bytes).
add_executable(test_bad_input_corpus api/test_bad_input_corpus.cpp)
target_compile_options(test_bad_input_corpus PRIVATE ${PCL_UFM_WARNINGS})
# PCL's own readers and writers (the PCL test clouds, the PLY bytes of the output).
target_link_libraries(test_bad_input_corpus PRIVATE pcl_ufm_test_support pcl_io GTest::Main)
target_compile_definitions(test_bad_input_corpus PRIVATE
  PCL_UFM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(test_bad_input_corpus DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Issue 7: malformed files given to the command-line tools.
add_test(NAME cli_malformed_files
  COMMAND ${CMAKE_COMMAND} -E env
    UFM_RECONSTRUCT=$<TARGET_FILE:ufm_reconstruct>
    UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
    UFM_MESH_QUALITY=$<TARGET_FILE:ufm_mesh_quality>
    bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/test_malformed_files.sh
      ${CMAKE_CURRENT_BINARY_DIR}/malformed_work)
set_tests_properties(cli_malformed_files PROPERTIES TIMEOUT 600)

# The Gabriel test compares with CGAL's own is_Gabriel: this test alone includes CGAL.
target_link_libraries(test_gabriel_test PRIVATE CGAL::CGAL)

# The pipeline sample end to end; skipped (77) on the real scan without ../shared/data.
foreach(part generated scan)
  add_test(NAME pipeline_tool_${part}
    COMMAND ${CMAKE_COMMAND} -E env
      UFM_PIPELINE=$<TARGET_FILE:ufm_pipeline>
      UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
      UFM_MESH_QUALITY=$<TARGET_FILE:ufm_mesh_quality>
      bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/test_pipeline.sh
        ${CMAKE_CURRENT_BINARY_DIR}/pipeline_work_${part}
        ${PROJECT_SOURCE_DIR}/../shared/data ${part})
  set_tests_properties(pipeline_tool_${part} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()

# The renderer: PNG signature, size, and a picture that is not uniform.
add_test(NAME render_tool
  COMMAND ${CMAKE_COMMAND} -E env
    UFM_RENDER=$<TARGET_FILE:ufm_render>
    UFM_GENERATE=$<TARGET_FILE:ufm_generate_cloud>
    UFM_RECONSTRUCT=$<TARGET_FILE:ufm_reconstruct>
    bash ${CMAKE_CURRENT_SOURCE_DIR}/samples/test_render.sh ${CMAKE_CURRENT_BINARY_DIR}/render_work)
set_tests_properties(render_tool PROPERTIES TIMEOUT 600)

# Issue 32: a short soak (the same process meshing clouds over and over, as a node does):
# memory flat after the warm-up, each mesh as its single run's; under the sanitizer
# build, no leak. The full soak is ufm_soak's default (1,000 runs).
add_executable(ufm_soak soak/ufm_soak.cpp)
target_compile_options(ufm_soak PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_soak PRIVATE pcl_ufm pcl_ufm_shapes)
add_test(NAME soak_short
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/run_soak.sh $<TARGET_FILE:ufm_soak> 90 4000)
set_tests_properties(soak_short PROPERTIES TIMEOUT 900)
