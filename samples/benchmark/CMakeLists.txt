# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmark against the peers (opt-in: -DPCL_UFM_BUILD_BENCHMARKS=ON). See
# BENCHMARK.md at the top of the tree and run_benchmark.sh here.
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
