// SPDX-License-Identifier: GPL-3.0-or-later
// The same mesh for the same input, whatever the thread count.
#include "test_support.h"

#include <gtest/gtest.h>

namespace {

namespace t = pcl_ufm::test;
using pcl_ufm::samples::Shape;

TEST(Determinism, SameMeshForOneTwoAndFourThreadsAndTwice)
{
  // Noise makes the iteration and the closing work, so that they are tested too.
  const std::vector<float> xyz = t::sampleCoordinates(Shape::pebble_with_hole, 8000, 0.05, 3);
  std::vector<std::vector<pcl_ufm::Triangle>> meshes;
  std::vector<pcl_ufm::ReconstructionStatistics> statistics(4);
  const unsigned int threads[4] = {1, 2, 4, 2};
  for (int run = 0; run < 4; ++run) {
    pcl_ufm::Parameters parameters;
    parameters.number_of_threads = threads[run];
    meshes.push_back(t::reconstruct(xyz, parameters, statistics[run]));
    ASSERT_FALSE(statistics[run].failed());
  }
  EXPECT_GT(statistics[0].iterations, 0);
  for (int run = 1; run < 4; ++run) {
    // Exactly the same triangles in the same order and orientation.
    EXPECT_EQ(meshes[run], meshes[0]) << "run " << run;
    EXPECT_EQ(statistics[run].matched_per_iteration, statistics[0].matched_per_iteration);
    EXPECT_EQ(statistics[run].rebuilt_umbrellas, statistics[0].rebuilt_umbrellas);
  }
}

TEST(Determinism, VolumetricClosingToo)
{
  // Noise of a fifth of the spacing leaves a large open region: the volumetric step
  // (minimum cut over tetrahedra) and the closing in pieces run, and the region is large
  // enough (over 4096 points) for the volume to collect its tetrahedra and faces on
  // several threads. A heap used differently before each run must not show either (the
  // triangulation's own face-side order depends on its memory layout).
  const std::vector<float> xyz = t::sampleCoordinates(Shape::torus, 20000, 0.20, 5);
  std::vector<std::vector<pcl_ufm::Triangle>> meshes;
  const unsigned int threads[4] = {1, 2, 3, 2};
  for (int run = 0; run < 4; ++run) {
    std::vector<std::vector<double>> clutter(run);
    for (auto& v : clutter)
      v.resize(5000 + 3000 * run);
    pcl_ufm::Parameters parameters;
    parameters.number_of_threads = threads[run];
    pcl_ufm::ReconstructionStatistics statistics;
    meshes.push_back(t::reconstruct(xyz, parameters, statistics));
    ASSERT_FALSE(statistics.failed());
    EXPECT_GT(statistics.volumetric_regions, 0u);
    EXPECT_GT(statistics.volumetric_points, 4096u);
  }
  for (int run = 1; run < 4; ++run)
    EXPECT_EQ(meshes[run], meshes[0]) << "run " << run;
}

TEST(Determinism, RegularGridThreeTimesInOneProcess)
{
  // Cospherical everywhere: every tie is met. The third run once differed from the
  // others through the order of a face's two tetrahedra.
  const std::vector<float> xyz = t::integerGrid(12);
  std::vector<std::vector<pcl_ufm::Triangle>> meshes;
  for (int run = 0; run < 4; ++run) {
    pcl_ufm::Parameters parameters;
    parameters.number_of_threads = 1;
    pcl_ufm::ReconstructionStatistics statistics;
    meshes.push_back(t::reconstruct(xyz, parameters, statistics));
  }
  for (int run = 1; run < 4; ++run)
    EXPECT_EQ(meshes[run], meshes[0]) << "run " << run;
}

TEST(Determinism, PaperScheduleToo)
{
  const std::vector<float> xyz = t::sampleCoordinates(Shape::bumpy_sphere, 6000, 0.05, 4);
  pcl_ufm::Parameters parameters;
  parameters.schedule = pcl_ufm::Schedule::jacobi;
  parameters.yield_to_neighbours = false;
  pcl_ufm::ReconstructionStatistics one, two;
  parameters.number_of_threads = 1;
  const auto a = t::reconstruct(xyz, parameters, one);
  parameters.number_of_threads = 2;
  const auto b = t::reconstruct(xyz, parameters, two);
  EXPECT_EQ(a, b);
}

} // namespace
