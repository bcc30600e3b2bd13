// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline's outlier filter: strays off a surface go, a sparse stretch of the
// surface stays (where PCL's statistical filter takes it), and the PCL filter contract
// (negative, removed indices, indices, non-finite points, small clouds).
#include "support/local_density_outlier_removal.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Filter = pcl_ufm::samples::LocalDensityOutlierRemoval<pcl::PointXYZ>;

/** A plane sampled at spacing 1 for x < 60 and at \a sparse_spacing for 60 <= x < 120,
 * 0 <= y < 60, then the strays: single points 6 spacings above the dense part and 15
 * above the sparse part, and a pair half a spacing apart. */
struct PlaneWithStrays {
  Cloud cloud;
  pcl::Indices surface, sparse, strays;

  explicit PlaneWithStrays(int sparse_spacing = 2)
  {
    auto add = [this](float x, float y, float z, pcl::Indices& into) {
      into.push_back(static_cast<pcl::index_t>(cloud.size()));
      cloud.push_back(pcl::PointXYZ(x, y, z));
    };
    for (int x = 0; x < 60; ++x)
      for (int y = 0; y < 60; ++y)
        add(x, y, 0.0f, surface);
    for (int x = 60; x < 120; x += sparse_spacing)
      for (int y = 0; y < 60; y += sparse_spacing) {
        add(x, y, 0.0f, sparse);
        surface.push_back(sparse.back());
      }
    add(10.3f, 10.6f, 6.0f, strays);
    add(40.5f, 20.2f, -6.0f, strays);
    add(25.1f, 50.4f, 7.0f, strays);
    add(90.4f, 30.3f, 15.0f, strays);
    add(30.2f, 30.1f, 8.0f, strays);
    add(30.7f, 30.1f, 8.0f, strays);
  }
};

pcl::Indices
filtered(Filter& filter)
{
  pcl::Indices kept;
  filter.filter(kept);
  std::sort(kept.begin(), kept.end());
  return kept;
}

TEST(LocalDensityOutlierRemoval, RemovesTheStraysAndKeepsASparseStretchOfSurface)
{
  PlaneWithStrays plane;
  Filter filter(true);
  filter.setInputCloud(plane.cloud.makeShared());
  EXPECT_EQ(filtered(filter), plane.surface);
  EXPECT_EQ(*filter.getRemovedIndices(), plane.strays);

  // The filtered cloud: the surface points, in their order.
  Cloud out;
  filter.filter(out);
  ASSERT_EQ(out.size(), plane.surface.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_EQ(out[i].getVector3fMap(), plane.cloud[plane.surface[i]].getVector3fMap());
}

TEST(LocalDensityOutlierRemoval, StatisticalOutlierRemovalTakesTheSparseStretch)
{
  // Why the pipeline does not use PCL's filter by default: one threshold for the
  // whole cloud removes the sparse part of the surface (nine times fewer points: the
  // test above shows how few the local rule takes of it) with the strays.
  PlaneWithStrays plane(3);
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> statistical;
  statistical.setInputCloud(plane.cloud.makeShared());
  statistical.setMeanK(16);
  statistical.setStddevMulThresh(2.0);
  pcl::Indices kept;
  statistical.filter(kept);
  std::size_t sparse_kept = 0;
  for (const pcl::index_t i : plane.sparse)
    sparse_kept += std::count(kept.begin(), kept.end(), i);
  EXPECT_LT(sparse_kept, plane.sparse.size() / 2);
}

TEST(LocalDensityOutlierRemoval, AtAJumpToThreeTimesTheSpacingTheSparseBorderMayGo)
{
  // The limit of the rule: where the spacing jumps to three times (nine times fewer
  // points), a sparse point at the border has dense points for most of its neighbours
  // and can be twice as far from its own as they are from theirs. The strays still go;
  // of the surface, only a few points in the sparse side's first column do.
  PlaneWithStrays plane(3);
  Filter filter(true);
  filter.setInputCloud(plane.cloud.makeShared());
  const pcl::Indices kept = filtered(filter);
  for (const pcl::index_t i : plane.strays)
    EXPECT_EQ(std::count(kept.begin(), kept.end(), i), 0) << "stray " << i;
  std::size_t surface_removed = 0;
  for (const pcl::index_t i : *filter.getRemovedIndices())
    if (std::find(plane.strays.begin(), plane.strays.end(), i) == plane.strays.end()) {
      ++surface_removed;
      EXPECT_LE(plane.cloud[i].x, 63.0f) << "surface point " << i;
    }
  EXPECT_LE(surface_removed, plane.sparse.size() / 50);
}

TEST(LocalDensityOutlierRemoval, NegativeGivesTheOutliers)
{
  PlaneWithStrays plane;
  Filter filter(true);
  filter.setInputCloud(plane.cloud.makeShared());
  filter.setNegative(true);
  EXPECT_EQ(filtered(filter), plane.strays);
  pcl::Indices removed = *filter.getRemovedIndices();
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, plane.surface);
}

TEST(LocalDensityOutlierRemoval, KeptOrganisedTheOutliersBecomeTheUserValue)
{
  PlaneWithStrays plane;
  Filter filter;
  filter.setInputCloud(plane.cloud.makeShared());
  filter.setKeepOrganized(true);
  Cloud out;
  filter.filter(out);
  ASSERT_EQ(out.size(), plane.cloud.size());
  for (const pcl::index_t i : plane.strays)
    EXPECT_TRUE(std::isnan(out[i].x)) << "stray " << i;
  for (const pcl::index_t i : plane.surface)
    EXPECT_EQ(out[i].getVector3fMap(), plane.cloud[i].getVector3fMap());
}

TEST(LocalDensityOutlierRemoval, AStrayCloseToTheSurfaceStays)
{
  // At half the spacing above the dense part a point is noise, not an outlier.
  PlaneWithStrays plane;
  plane.cloud.push_back(pcl::PointXYZ(20.5f, 40.5f, 0.5f));
  Filter filter;
  filter.setInputCloud(plane.cloud.makeShared());
  const pcl::Indices kept = filtered(filter);
  EXPECT_EQ(kept.back(), static_cast<pcl::index_t>(plane.cloud.size() - 1));
  EXPECT_EQ(kept.size(), plane.surface.size() + 1);
}

TEST(LocalDensityOutlierRemoval, NonFinitePointsAreInNeitherOutput)
{
  PlaneWithStrays plane;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  plane.cloud.push_back(pcl::PointXYZ(nan, 1.0f, 1.0f));
  plane.cloud.push_back(pcl::PointXYZ(1.0f, inf, 1.0f));
  plane.cloud.is_dense = false;
  const pcl::index_t first_bad = static_cast<pcl::index_t>(plane.cloud.size() - 2);
  for (const bool negative : {false, true}) {
    Filter filter(true);
    filter.setInputCloud(plane.cloud.makeShared());
    filter.setNegative(negative);
    const pcl::Indices kept = filtered(filter);
    EXPECT_EQ(kept, negative ? plane.strays : plane.surface);
    const pcl::Indices& removed = *filter.getRemovedIndices();
    EXPECT_EQ(removed.size(), plane.cloud.size() - kept.size());
    EXPECT_EQ(std::count(removed.begin(), removed.end(), first_bad), 1);
    EXPECT_EQ(std::count(removed.begin(), removed.end(), first_bad + 1), 1);
  }
}

TEST(LocalDensityOutlierRemoval, OnlyTheIndicesAreFilteredAndSearched)
{
  // The dense part alone, with two of its strays: the neighbours come from these
  // indices only, and nothing else is returned.
  PlaneWithStrays plane;
  pcl::IndicesPtr subset(new pcl::Indices);
  for (const pcl::index_t i : plane.surface)
    if (plane.cloud[i].x < 60.0f)
      subset->push_back(i);
  subset->push_back(plane.strays[0]);
  subset->push_back(plane.strays[1]);
  Filter filter;
  filter.setInputCloud(plane.cloud.makeShared());
  filter.setIndices(subset);
  pcl::Indices expected(subset->begin(), subset->end() - 2);
  EXPECT_EQ(filtered(filter), expected);
}

TEST(LocalDensityOutlierRemoval, DuplicatesAndTinyCloudsKeepTheirPoints)
{
  // Every point twice: each one's figure and its neighbours' shrink alike.
  Cloud twice;
  for (int x = 0; x < 30; ++x)
    for (int y = 0; y < 30; ++y)
      for (int copy = 0; copy < 2; ++copy)
        twice.push_back(pcl::PointXYZ(x, y, 0.0f));
  Filter filter;
  filter.setInputCloud(twice.makeShared());
  EXPECT_EQ(filtered(filter).size(), twice.size());

  for (std::size_t n = 0; n <= 3; ++n) {
    Cloud tiny;
    for (std::size_t i = 0; i < n; ++i)
      tiny.push_back(pcl::PointXYZ(static_cast<float>(i), 0.0f, 0.0f));
    Filter small;
    small.setInputCloud(tiny.makeShared());
    EXPECT_EQ(filtered(small).size(), n) << n << " points";
  }
}

TEST(LocalDensityOutlierRemoval, BadParametersGiveNoPoints)
{
  PlaneWithStrays plane;
  for (const int k : {0, -3}) {
    Filter filter;
    filter.setInputCloud(plane.cloud.makeShared());
    filter.setMeanK(k);
    EXPECT_TRUE(filtered(filter).empty()) << "k " << k;
  }
  for (const double ratio : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    Filter filter;
    filter.setInputCloud(plane.cloud.makeShared());
    filter.setDensityRatioThresh(ratio);
    EXPECT_TRUE(filtered(filter).empty()) << "ratio " << ratio;
  }
}

} // namespace
