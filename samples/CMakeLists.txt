# SPDX-License-Identifier: GPL-3.0-or-later
# Closed synthetic shapes of known topology (sampled clouds): the demo's default cloud
# and the tests' shapes; PCL point types only, no file IO.
add_library(pcl_ufm_shapes STATIC shapes/synthetic_shapes.cpp)
target_include_directories(pcl_ufm_shapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pcl_ufm_shapes PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(pcl_ufm_shapes PUBLIC pcl_common)

# Support of the samples (and of the tests of the samples): point and mesh files, the
# shared options and report, the rasterizer, the pipeline's outlier filter (pcl_filters).
# libpng writes the renderer's pictures (libpng-dev).
find_package(PNG REQUIRED)

add_library(pcl_ufm_sample_support STATIC
  support/point_cloud_io.cpp
  support/ply_reader.cpp
  support/obj_reader.cpp
  support/mesh_writers.cpp
  support/mesh_io.cpp
  support/progress_line.cpp
  support/reconstruction_options.cpp
  support/reconstruction_report.cpp
  support/mesh_smoothing.cpp
  support/png_writer.cpp
  support/software_renderer.cpp)
target_include_directories(pcl_ufm_sample_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pcl_ufm_sample_support PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(pcl_ufm_sample_support
  PUBLIC pcl_ufm pcl_ufm_shapes pcl_io pcl_filters PRIVATE PNG::PNG)

add_executable(ufm_reconstruct ufm_reconstruct.cpp)
target_compile_options(ufm_reconstruct PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_reconstruct PRIVATE pcl_ufm pcl_ufm_sample_support)

add_executable(ufm_generate_cloud ufm_generate_cloud.cpp)
target_compile_options(ufm_generate_cloud PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_generate_cloud PRIVATE pcl_ufm_sample_support)

install(TARGETS ufm_reconstruct ufm_generate_cloud RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Installed tools find the installed library next to them.
set_target_properties(ufm_reconstruct ufm_generate_cloud PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Quality figures of any mesh against its points (issue 3).
add_executable(ufm_mesh_quality ufm_mesh_quality.cpp)
target_compile_options(ufm_mesh_quality PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_mesh_quality PRIVATE pcl_ufm pcl_ufm_sample_support)
install(TARGETS ufm_mesh_quality RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ufm_mesh_quality PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# A PCL pipeline: outlier removal, reconstruction, optional smoothing (issue 6).
add_executable(ufm_pipeline ufm_pipeline.cpp)
target_compile_options(ufm_pipeline PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_pipeline PRIVATE pcl_ufm pcl_ufm_sample_support)
install(TARGETS ufm_pipeline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ufm_pipeline PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Pictures off screen with a software rasterizer (issue 6).
add_executable(ufm_render ufm_render.cpp)
target_compile_options(ufm_render PRIVATE ${PCL_UFM_WARNINGS})
target_link_libraries(ufm_render PRIVATE pcl_ufm pcl_ufm_sample_support)
install(TARGETS ufm_render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ufm_render PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if(PCL_UFM_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
