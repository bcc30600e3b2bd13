// SPDX-License-Identifier: GPL-3.0-or-later
// A PCL filter that removes the points much sparser than their own neighbourhood.
// PCL's StatisticalOutlierRemoval compares every point's mean neighbour distance with
// one threshold for the whole cloud, so it also removes sparse *surface* points (the
// inner sides of legs seen at grazing angles), and the reconstruction then spans the
// gaps they leave; RadiusOutlierRemoval has the same global radius. PCL has no filter
// relative to the local density.
#pragma once

#include <pcl/filters/filter_indices.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace pcl_ufm {
namespace samples {

/** Removes the points that are sparse against their own neighbourhood: a point is an
 * outlier when its mean distance to its k nearest neighbours is more than
 * setDensityRatioThresh() times the median of the same figure over those neighbours.
 *
 * On a surface the density changes smoothly, or by the overlap of scans (twice the
 * points where two views overlap changes the mean distance by a factor of about
 * sqrt(2)), so a sparse stretch of surface keeps its points: their neighbours are as
 * sparse. A stray point off the surface (a mixed pixel, a reflection) has surface
 * points for neighbours, each much closer to its own neighbours than the stray is.
 *
 * Non-finite points are never inliers (nor outliers): they are in neither output, and
 * in the removed indices when those are extracted. Neighbours are searched among the
 * finite points of the filter's indices. With fewer than two finite points nothing is
 * an outlier. */
template <typename PointT>
class LocalDensityOutlierRemoval : public pcl::FilterIndices<PointT> {
 public:
  using Ptr = std::shared_ptr<LocalDensityOutlierRemoval<PointT>>;

  explicit LocalDensityOutlierRemoval(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    filter_name_ = "LocalDensityOutlierRemoval";
  }

  /** Neighbours whose mean distance is a point's figure, k >= 1 (default 16). */
  void
  setMeanK(int k)
  {
    mean_k_ = k;
  }
  int
  getMeanK() const
  {
    return mean_k_;
  }

  /** A point is an outlier when its figure is more than this many times its
   * neighbours' median figure (default 2). */
  void
  setDensityRatioThresh(double ratio)
  {
    ratio_ = ratio;
  }
  double
  getDensityRatioThresh() const
  {
    return ratio_;
  }

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::Filter<PointT>::filter_name_;
  using pcl::Filter<PointT>::getClassName;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;
  using pcl::FilterIndices<PointT>::removed_indices_;

  void
  applyFilter(pcl::Indices& indices) override
  {
    indices.clear();
    removed_indices_->clear();
    if (mean_k_ < 1 || !(ratio_ > 0.0)) {
      PCL_ERROR("[pcl_ufm::samples::%s::applyFilter] mean k %d and ratio %g must be "
                "positive: no point is kept.\n",
                getClassName().c_str(),
                mean_k_,
                ratio_);
      return;
    }
    // The finite points, and where each is among them.
    pcl::IndicesPtr finite(new pcl::Indices);
    std::vector<int> position(input_->size(), -1);
    for (const pcl::index_t i : *indices_) {
      const PointT& p = (*input_)[i];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
        position[i] = static_cast<int>(finite->size());
        finite->push_back(i);
      }
    }
    const std::size_t n = finite->size();
    // Each finite point's figure and its k neighbours (by position among the finite
    // points). The tree holds n >= k + 1 points, so every query finds k + 1.
    const int k = n > 1 ? static_cast<int>(std::min<std::size_t>(mean_k_, n - 1)) : 0;
    std::vector<float> mean_distance(n, 0.0f);
    std::vector<int> neighbours(n * k);
    if (k > 0) {
      // Sorted results, so that the same cloud gives the same neighbours.
      pcl::search::KdTree<PointT> tree(true);
      tree.setInputCloud(input_, finite);
      pcl::Indices found;
      std::vector<float> squared;
      for (std::size_t a = 0; a < n; ++a) {
        const pcl::index_t self = (*finite)[a];
        tree.nearestKSearch((*input_)[self], k + 1, found, squared);
        double sum = 0.0;
        int taken = 0;
        for (std::size_t j = 0; j < found.size() && taken < k; ++j) {
          if (found[j] == self)
            continue; // the query point (a duplicate of it counts, at distance 0)
          sum += std::sqrt(static_cast<double>(squared[j]));
          neighbours[a * k + taken++] = position[found[j]];
        }
        mean_distance[a] = static_cast<float>(sum / k);
      }
    }
    std::vector<bool> outlier(n, false);
    std::vector<float> around(k);
    for (std::size_t a = 0; a < n && k > 0; ++a) {
      for (int j = 0; j < k; ++j)
        around[j] = mean_distance[neighbours[a * k + j]];
      const auto middle = around.begin() + k / 2;
      std::nth_element(around.begin(), middle, around.end());
      outlier[a] = mean_distance[a] > ratio_ * *middle;
    }

    indices.reserve(n);
    for (const pcl::index_t i : *indices_) {
      const int a = position[i];
      const bool kept = a >= 0 && outlier[a] == negative_;
      if (kept)
        indices.push_back(i);
      else if (extract_removed_indices_)
        removed_indices_->push_back(i);
    }
  }

 private:
  int mean_k_ = 16;
  double ratio_ = 2.0;
};

} // namespace samples
} // namespace pcl_ufm
