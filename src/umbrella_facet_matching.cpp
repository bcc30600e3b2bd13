// SPDX-License-Identifier: GPL-3.0-or-later
#ifdef PCL_NO_PRECOMPILE
#error "pcl_ufm ships explicit instantiations: build it without PCL_NO_PRECOMPILE"
#endif

#include <pcl_ufm/impl/umbrella_facet_matching.hpp>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

// The common point types with x, y, z.
PCL_INSTANTIATE(UmbrellaFacetMatching,
                (pcl::PointXYZ)(pcl::PointXYZI)(pcl::PointXYZL)(pcl::PointXYZRGB)(
                    pcl::PointXYZRGBA)(pcl::PointXYZRGBL)(pcl::PointNormal)(
                    pcl::PointXYZRGBNormal)(pcl::PointXYZINormal)(pcl::PointXYZLNormal))
