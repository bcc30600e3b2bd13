// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "large_array.h"

#include <cstdint>

namespace pcl_ufm {

/** Minimum s-t cut of a graph with terminal capacities, by the augmenting-path method
 * of Boykov and Kolmogorov (search trees grown from both terminals and reused), on flat
 * arrays: per node a few words, per arc a head, its reverse and a residual capacity.
 * Deterministic: the result depends only on the order in which edges were added. */
class MinCut {
 public:
  explicit MinCut(std::size_t nodes);

  /** Capacities from the source to \a node and from \a node to the sink (added up). */
  void
  addTerminal(std::uint32_t node, double source, double sink);
  /** The edges come in two passes over the same edges in the same order: countEdge
   * for each, then addEdge for each. The arcs are then placed where they belong as they
   * come, with no list of edges beside them (in the volume's closing at 1M points, a
   * list of 64 MB beside the arcs at a batch's peak). */
  void
  countEdge(std::uint32_t a, std::uint32_t b)
  {
    ++first_[a + 1];
    ++first_[b + 1];
  }
  /** An edge with capacity \a forward from a to b and \a backward from b to a (counted
   * before, in this order). */
  void
  addEdge(std::uint32_t a, std::uint32_t b, double forward, double backward);

  /** Computes a maximum flow; returns its value. Call once, after every edge. */
  double
  solve();
  /** After solve(): whether \a node is on the source side of a minimum cut (reached from
   * the source in the residual graph). */
  bool
  onSourceSide(std::uint32_t node) const
  {
    return parent_[node] != kFree && !in_sink_tree_[node];
  }

 private:
  static constexpr std::int32_t kFree = -1;
  static constexpr std::int32_t kTerminal = -2;
  static constexpr std::int32_t kOrphan = -3;

  void
  placeArcs();
  void
  build();
  void
  augment(std::uint32_t middle);
  void
  adoptOrphans();
  void
  activate(std::uint32_t node);

  // Huge-page arrays: a batch of the volume's closing has millions of arcs, and its
  // graph's memory is fresh each time.
  std::size_t nodes_;
  LargeArray<double> terminal_; ///< source minus sink residual, per node
  double flow_ = 0.0;

  /** nodes + 1: arcs of node i are first_[i]..; before placeArcs, arcs counted at node
   * i - 1. */
  LargeArray<std::uint32_t> first_;
  LargeArray<std::uint32_t> fill_;   ///< per node while edges come: its next arc
  bool arcs_placed_ = false;
  LargeArray<std::uint32_t> head_;   ///< per arc
  LargeArray<std::uint32_t> sister_; ///< per arc: its reverse
  LargeArray<double> residual_;      ///< per arc

  LargeArray<std::int32_t> parent_; ///< arc to the parent in its tree, or kFree etc.
  LargeArray<std::uint8_t> in_sink_tree_;
  LargeArray<std::uint32_t> stamp_, distance_;
  LargeArray<std::uint8_t> queued_;
  LargeArray<std::uint32_t> active_; ///< FIFO, read from active_head_
  std::size_t active_head_ = 0;
  LargeArray<std::uint32_t> orphans_;
  std::uint32_t time_ = 0;
};

} // namespace pcl_ufm
