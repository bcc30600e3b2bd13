# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmark against the peers (opt-in: -DPCL_UFM_BUILD_BENCHMARKS=ON). See
# BENCHMARK.md at the top of the tree and run_all_benchmarks.sh here, its one command
# (the peers, the floor and the fidelity benchmarks, then the page).
find_package(PCL 1.10 REQUIRED COMPONENTS common io search kdtree features surface)
find_package(CGAL REQUIRED)

# One method on one cloud, in its own process (the driver runs it per method).
add_executable(ufm_bench_method bench_method.cpp)
target_compile_options(ufm_bench_method PRIVATE ${PCL_UFM_WARNINGS})
target_include_directories(ufm_bench_method PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(ufm_bench_method PRIVATE
  pcl_ufm pcl_ufm_sample_support CGAL::CGAL
  pcl_common pcl_io pcl_search pcl_kdtree pcl_features pcl_surface)

# The driver: child processes, timeouts, quality figures, Markdown and CSV.
add_executable(ufm_benchmark benchmark_driver.cpp)
target_compile_options(ufm_benchmark PRIVATE ${PCL_UFM_WARNINGS})

# The clouds of the scale sweep: random subsets and area-uniform surface samples.
add_executable(ufm_bench_sample bench_sample.cpp)
target_compile_options(ufm_bench_sample PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_bench_sample PRIVATE pcl_ufm_sample_support)

# The whole reconstruction against CGAL's Delaunay alone, side by side (issue 5).
add_executable(ufm_bench_floor bench_floor.cpp)
target_compile_options(ufm_bench_floor PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_bench_floor PRIVATE pcl_ufm pcl_ufm_sample_support CGAL::CGAL)

# Clouds with a known truth: generated closed shapes and a virtual range scanner.
add_library(ufm_bench_truth STATIC
  closed_shapes.cpp triangle_mesh.cpp virtual_scanner.cpp)
target_include_directories(ufm_bench_truth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(ufm_bench_truth PRIVATE ${PCL_UFM_WARNINGS})
# CGAL configured as for the library (TBB or not): libpcl_ufm exports the CGAL template
# instances it uses, and they interpose the same instances here. With TBB, CGAL's
# kd-tree (inside the AABB trees of the remeshing and the scanner) keeps its nodes in a
# TBB vector; the two builds would not agree on its layout (a deadlock in an AABB tree's
# query).
target_link_libraries(ufm_bench_truth
  PUBLIC pcl_ufm Eigen3::Eigen
  PRIVATE pcl_ufm_sample_support CGAL::CGAL ${PCL_UFM_TBB_LIBRARY})
target_link_libraries(ufm_bench_sample PRIVATE ufm_bench_truth)

if(PCL_UFM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(name test_closed_shapes test_virtual_scanner test_closing_tubes)
    add_executable(${name} ${name}.cpp)
    target_compile_options(${name} PRIVATE ${PCL_UFM_WARNINGS})
    target_link_libraries(${name} PRIVATE ufm_bench_truth GTest::GTest GTest::Main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endforeach()
  add_test(NAME truth_tools
    COMMAND ${CMAKE_COMMAND} -E env UFM_BENCH_SAMPLE=$<TARGET_FILE:ufm_bench_sample>
      bash ${CMAKE_CURRENT_SOURCE_DIR}/test_truth_tools.sh
        ${CMAKE_CURRENT_BINARY_DIR}/truth_tools_work)
  set_tests_properties(truth_tools PROPERTIES TIMEOUT 600)
endif()
