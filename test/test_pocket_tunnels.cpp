// SPDX-License-Identifier: GPL-3.0-or-later
// Bubbles the volumetric step's cut encloses: tunnelled to the rest of their label, or
// given the label around them where they touch that rest at a corner.
#include "pocket_tunnels.h"
#include "volume_nodes.h"

#include <gtest/gtest.h>

namespace {

using pcl_ufm::kBeyond;
using pcl_ufm::kNoCell;
using pcl_ufm::tunnelPockets;

/** A row of four tetrahedra, face to face: 0 has a face on a tetrahedron of unknown
 * label, 1 and 3 on the infinite side. Labels inside, outside, inside, outside: node 2
 * is an inside pocket, with outside on both its faces. */
struct Row {
  std::vector<std::uint32_t> side_nodes = {kBeyond, 0, 0, 1, 1, kNoCell, 1, 2, 2, 3, 3, kNoCell};
  /** Four corners per node, no corner shared unless a test says so. */
  pcl_ufm::LargeArray<std::uint32_t> corners = {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23, 30, 31, 32, 33};
  std::vector<std::uint8_t> outside = {0, 1, 0, 1};
};

TEST(PocketTunnels, AnEnclosedPocketIsTunnelledToItsLabel)
{
  Row row;
  const auto report = tunnelPockets(pcl_ufm::FaceNeighbours(row.side_nodes, row.outside.size()), row.corners, row.outside);
  EXPECT_EQ(report.pockets, 1u);
  EXPECT_EQ(report.tunnelled, 1u);
  EXPECT_EQ(report.dissolved, 0u);
  EXPECT_EQ(report.flipped, 1u);
  // Node 1, between the pocket and node 0 (inside, not enclosed), is inside now.
  EXPECT_EQ(row.outside, (std::vector<std::uint8_t>{0, 0, 0, 1}));
}

TEST(PocketTunnels, APocketTouchingItsLabelAtACornerTakesTheLabelAroundIt)
{
  Row row;
  row.corners[8] = 3; // node 2 shares corner 3 with node 0
  const auto report = tunnelPockets(pcl_ufm::FaceNeighbours(row.side_nodes, row.outside.size()), row.corners, row.outside);
  EXPECT_EQ(report.pockets, 1u);
  EXPECT_EQ(report.dissolved, 1u);
  EXPECT_EQ(report.tunnelled, 0u);
  EXPECT_EQ(row.outside, (std::vector<std::uint8_t>{0, 1, 1, 1}));
}

TEST(PocketTunnels, APocketFurtherThanTheTunnelLengthStays)
{
  Row row;
  const auto report = tunnelPockets(pcl_ufm::FaceNeighbours(row.side_nodes, row.outside.size()), row.corners, row.outside, 0);
  EXPECT_EQ(report.pockets, 1u);
  EXPECT_EQ(report.tunnelled, 0u);
  EXPECT_EQ(row.outside, (std::vector<std::uint8_t>{0, 1, 0, 1}));
}

TEST(PocketTunnels, AnOutsidePocketIsTunnelledToTheInfiniteSide)
{
  // Inside, outside, inside in a row, the unknown label before it and the infinite
  // side after it; apart, two outside nodes beside the unknown label (the outside
  // region). Node 1 is an outside pocket: relabelling node 2 opens it to the infinite
  // side. Node 2 was a pocket too (inside, not its label's largest): the tunnel
  // through it leaves nothing of it to tunnel.
  std::vector<std::uint32_t> side_nodes = {kBeyond, 0, 0, 1, 1, 2, 2, kNoCell, kBeyond, 3, 3, 4};
  pcl_ufm::LargeArray<std::uint32_t> corners = {0,  1,  2,  3,  10, 11, 12, 13, 20, 21,
                                        22, 23, 30, 31, 32, 33, 40, 41, 42, 43};
  std::vector<std::uint8_t> outside = {0, 1, 0, 1, 1};
  const auto report = tunnelPockets(pcl_ufm::FaceNeighbours(side_nodes, outside.size()), corners, outside);
  EXPECT_EQ(report.pockets, 1u);
  EXPECT_EQ(report.tunnelled, 1u);
  EXPECT_EQ(report.flipped, 1u);
  EXPECT_EQ(outside, (std::vector<std::uint8_t>{0, 1, 1, 1, 1}));
}

TEST(PocketTunnels, EachLabelsLargestComponentIsNoPocket)
{
  // Everything enclosed (no unknown label, no infinite side): two inside nodes and
  // one outside node, each its label's largest component.
  std::vector<std::uint32_t> side_nodes = {0, 1, 1, 2};
  pcl_ufm::LargeArray<std::uint32_t> corners = {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23};
  std::vector<std::uint8_t> outside = {0, 0, 1};
  const auto report = tunnelPockets(pcl_ufm::FaceNeighbours(side_nodes, outside.size()), corners, outside);
  EXPECT_EQ(report.pockets, 0u);
  EXPECT_EQ(outside, (std::vector<std::uint8_t>{0, 0, 1}));
}

} // namespace
