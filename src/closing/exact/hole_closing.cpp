// SPDX-License-Identifier: GPL-3.0-or-later
#include "closing/exact/hole_closing.h"

#include "closing/exact/patch_topology.h"
#include "closing/surface_points.h"

#include <cadical.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcl_ufm {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

/** A Delaunay triangle up to this many times the median matched triangle size is near:
 * a step along the surface, not across the volume. */
constexpr float kNearSizeFactor = 4.0f;

/** The work of a SAT round beyond its pass over the free triangles (the cuts, reading
 * the solution), in SatWork's unit: on a region of 58 free triangles a round takes
 * about as long as a pass over 7,000. */
constexpr std::size_t kSatRoundWork = 10000;

/** One region as an exact problem, solved by backtracking. */
class RegionSolver {
 public:
  enum class Result { solved, no_solution, too_large };

  RegionSolver(const TriangleTable& table,
               const MatchingIndices& indices,
               std::vector<std::uint8_t>& in_mesh,
               const ClosingLimits& limits)
  : table_(table)
  , indices_(indices)
  , in_mesh_(in_mesh)
  , limits_(limits)
  , vertex_local_(table.vertex_count, kNone)
  , triangle_local_(table.triangleCount(), kNone)

  , edge_local_(table.edgeCount(), kNone)
  , total_node_budget_(limits.search_base_nodes +
                       limits.search_nodes_per_point * table.vertex_count)
  , sat_conflicts_left_(limits.sat_total_conflicts > 0
                            ? limits.sat_total_conflicts
                            : limits.sat_base_conflicts +
                                  limits.sat_conflicts_per_point * table.vertex_count)
  {}

  /** Solves the region of \a points; on success the mesh is updated. */
  Result
  solve(const std::vector<std::uint32_t>& points,
        std::size_t& added,
        std::size_t& removed)
  {
    Result result = Result::no_solution;
    if (build(points)) {
      nodes_ = 0;
      aborted_ = false;
      if (excludeDisallowed() && propagateFixed()) {
        const std::size_t after_propagation = trail_.size();
        bool found = free_.size() <= limits_.region_triangles && search();
        // Backtracking gave up (no proof that there is no solution), or the region is
        // too large for it: the same problem as a SAT instance.
        if (!found && (aborted_ || free_.size() > limits_.region_triangles)) {
          undo(after_propagation);
          found = solveBySat();
        }
        if (found) {
          apply(added, removed);
          result = Result::solved;
        }
      }
    }
    else {
      result = Result::too_large;
    }
    clear(points);
    return result;
  }

 private:
  enum Decision : std::uint8_t { undecided = 0, chosen = 1, excluded = 2 };

  /** The region as SAT: a variable per undecided free triangle; every region edge in 0
   * or 2 triangles (exactly one more where one is there already); every point with a
   * triangle. "One fan per point" is added lazily: where a solution gives a point two
   * cycles, each cycle is cut (all of it, plus anything else at the point, is
   * forbidden) and the instance solved again. Decisions default to keeping the
   * triangles the umbrellas wanted, so solutions stay near the matching. */
  bool
  solveBySat()
  {
    // Out of budget: no instance to build.
    if (satConflictsAllowed() == 0)
      return false;
    CaDiCaL::Solver solver;
    solver.set("quiet", 1); // its progress messages go to stdout otherwise
    auto variable = [](std::uint32_t i) { return static_cast<int>(i) + 1; };
    for (std::uint32_t i = 0; i < free_.size(); ++i)
      if (decision_[i] == excluded) {
        solver.add(-variable(i));
        solver.add(0);
      }
    std::vector<int> on_edge;
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      on_edge.clear();
      for (std::uint32_t a = edge_offsets_[e]; a < edge_offsets_[e + 1]; ++a)
        if (decision_[edge_free_[a]] == undecided)
          on_edge.push_back(variable(edge_free_[a]));
      if (count_[e] >= 2) {
        for (const int x : on_edge) {
          solver.add(-x);
          solver.add(0);
        }
        continue;
      }
      if (count_[e] == 1) {
        // Exactly one of them.
        if (on_edge.empty())
          return false;
        for (const int x : on_edge)
          solver.add(x);
        solver.add(0);
        for (std::size_t i = 0; i < on_edge.size(); ++i)
          for (std::size_t j = i + 1; j < on_edge.size(); ++j) {
            solver.add(-on_edge[i]);
            solver.add(-on_edge[j]);
            solver.add(0);
          }
        continue;
      }
      // None or two: no single one, and never three.
      for (std::size_t i = 0; i < on_edge.size(); ++i) {
        solver.add(-on_edge[i]);
        for (std::size_t j = 0; j < on_edge.size(); ++j)
          if (j != i)
            solver.add(on_edge[j]);
        solver.add(0);
      }
      for (std::size_t i = 0; i < on_edge.size(); ++i)
        for (std::size_t j = i + 1; j < on_edge.size(); ++j)
          for (std::size_t k = j + 1; k < on_edge.size(); ++k) {
            solver.add(-on_edge[i]);
            solver.add(-on_edge[j]);
            solver.add(-on_edge[k]);
            solver.add(0);
          }
    }
    std::vector<int> at_point;
    for (std::uint32_t p = 0; p < region_.size(); ++p)
      if (fixed_at_[p] == 0) {
        at_point.clear();
        for (std::uint32_t i = point_free_offsets_[p]; i < point_free_offsets_[p + 1];
             ++i)
          if (decision_[point_free_[i]] == undecided)
            at_point.push_back(variable(point_free_[i]));
        if (at_point.empty())
          return false;
        for (const int x : at_point)
          solver.add(x);
        solver.add(0);
      }

    // Phases once every variable exists.
    for (std::uint32_t i = 0; i < free_.size(); ++i)
      if (decision_[i] != excluded)
        solver.phase(indices_.absolute(free_[i]) == 3 ? variable(i) : -variable(i));
    // A region that converges does so in few conflicts (on the shared scans and the
    // noisy Igea samplings at most 3,260 clauses learnt over all its rounds, and at
    // most 2e7 times its free triangles); one that does not goes on cutting, and a
    // conflict costs more the larger the instance (on the raw bunny 362k, 100 rounds of
    // 15,000 free triangles took 20 s, for nothing). Its clauses learnt over all its
    // rounds are bounded by a work budget over its size, so that it cannot take the
    // time of the regions after it.
    const std::size_t region_conflicts =
        limits_.sat_region_work / std::max<std::size_t>(free_.size(), 1);
    LearnedClauseCounter learned;
    solver.connect_learner(&learned);
    for (std::size_t round = 0; round < limits_.sat_rounds; ++round) {
      // The closing's budget is charged by chargeSatRound, the region's the clauses
      // learnt: both depend on nothing but the input, so the result stays
      // deterministic.
      const std::size_t region_left =
          region_conflicts - std::min(learned.count, region_conflicts);
      const std::size_t conflicts = std::min(satConflictsAllowed(), region_left);
      if (conflicts == 0)
        return false;
      solver.limit("conflicts", static_cast<int>(conflicts));
      const std::size_t learned_before = learned.count;
      const int status = solver.solve();
      chargeSatRound(learned.count - learned_before);
      if (status != 10)
        return false; // unsatisfiable, or out of budget
      for (std::uint32_t i = 0; i < free_.size(); ++i)
        if (decision_[i] != excluded)
          decision_[i] = solver.val(variable(i)) > 0 ? chosen : undecided;
      if (cutMultipleFans(solver))
        continue;
      shape_cuts_.clear();
      if (closesLikeAHole(&shape_cuts_))
        return true;
      // Pieces closed through a handle, or bubbles: never those choices together again.
      for (const std::vector<std::uint32_t>& cut : shape_cuts_) {
        for (const std::uint32_t i : cut)
          solver.add(-variable(i));
        solver.add(0);
      }
    }
    return false;
  }

  /** Conflicts the closing's budget allows the next SAT round of this region; 0: none.
   * A shared budget (SatWork) must cover the round's pass over the free triangles and
   * its conflicts at as much again each; the closing's own allows sat_total_rounds
   * rounds, each charged its whole conflict limit. */
  std::size_t
  satConflictsAllowed() const
  {
    const std::size_t free = std::max<std::size_t>(free_.size(), 1);
    if (const SatWork* shared = limits_.shared_sat_work) {
      const std::size_t pass = free_.size() + kSatRoundWork;
      return shared->left < pass
                 ? 0
                 : std::min(limits_.sat_conflicts, (shared->left - pass) / free);
    }
    return sat_rounds_used_ >= limits_.sat_total_rounds
               ? 0
               : std::min(limits_.sat_conflicts, sat_conflicts_left_);
  }

  /** Charges a SAT round of this region that learnt \a learnt clauses to the closing's
   * budget (satConflictsAllowed). */
  void
  chargeSatRound(std::size_t learnt)
  {
    if (SatWork* shared = limits_.shared_sat_work) {
      shared->left -=
          std::min(shared->left, free_.size() + kSatRoundWork + learnt * free_.size());
      return;
    }
    ++sat_rounds_used_;
    sat_conflicts_left_ -= std::min(limits_.sat_conflicts, sat_conflicts_left_);
  }

  /** Adds cuts for every point whose chosen triangles form more than one cycle; returns
   * whether there was any. */
  bool
  cutMultipleFans(CaDiCaL::Solver& solver)
  {
    bool cut = false;
    std::vector<std::uint32_t> cycle_free, other_free;
    for (std::uint32_t p = 0; p < region_.size(); ++p) {
      // The link of p with, per link edge, its free triangle (kNone: fixed).
      const std::uint32_t v = region_[p];
      fan_.clear();
      std::uint32_t a, b;
      for (std::uint32_t i = point_fixed_offsets_[p]; i < point_fixed_offsets_[p + 1];
           ++i) {
        table_.otherCorners(point_fixed_[i], v, a, b);
        fan_.push_back({a, b, kNone});
      }
      for (std::uint32_t i = point_free_offsets_[p]; i < point_free_offsets_[p + 1];
           ++i)
        if (decision_[point_free_[i]] == chosen) {
          table_.otherCorners(free_[point_free_[i]], v, a, b);
          fan_.push_back({a, b, point_free_[i]});
        }
      // Walk the cycles (the edge clauses make every link node of degree 2 here).
      std::vector<char> used(fan_.size(), 0);
      std::size_t cycles = 0;
      for (std::size_t start = 0; start < fan_.size(); ++start)
        if (!used[start]) {
          ++cycles;
          std::uint32_t node = fan_[start].b;
          used[start] = 1;
          for (bool extended = true; extended;) {
            extended = false;
            for (std::size_t i = 0; i < fan_.size(); ++i)
              if (!used[i] && (fan_[i].a == node || fan_[i].b == node)) {
                used[i] = 2 + static_cast<char>(cycles % 100);
                node = fan_[i].a == node ? fan_[i].b : fan_[i].a;
                extended = true;
                break;
              }
          }
          fan_[start].cycle = static_cast<std::uint32_t>(cycles);
          for (std::size_t i = 0; i < fan_.size(); ++i)
            if (used[i] == 2 + static_cast<char>(cycles % 100))
              fan_[i].cycle = static_cast<std::uint32_t>(cycles), used[i] = 1;
        }
      if (cycles <= 1)
        continue;
      cut = true;
      // For each cycle: if all its free triangles are chosen, no other free triangle at
      // p may be (its fixed part, if any, then is the whole fan).
      for (std::uint32_t c = 1; c <= cycles; ++c) {
        cycle_free.clear();
        other_free.clear();
        bool other_fixed = false;
        for (const FanEdge& edge : fan_) {
          if (edge.cycle == c) {
            if (edge.free != kNone)
              cycle_free.push_back(edge.free);
          }
          else if (edge.free == kNone)
            other_fixed = true;
        }
        for (std::uint32_t i = point_free_offsets_[p]; i < point_free_offsets_[p + 1];
             ++i) {
          const std::uint32_t f = point_free_[i];
          if (decision_[f] != excluded &&
              std::find(cycle_free.begin(), cycle_free.end(), f) == cycle_free.end())
            other_free.push_back(f);
        }
        if (other_fixed) {
          for (const std::uint32_t f : cycle_free)
            solver.add(-(static_cast<int>(f) + 1));
          solver.add(0);
        }
        for (const std::uint32_t g : other_free) {
          for (const std::uint32_t f : cycle_free)
            solver.add(-(static_cast<int>(f) + 1));
          solver.add(-(static_cast<int>(g) + 1));
          solver.add(0);
        }
      }
    }
    return cut;
  }

  /** Counts the clauses the solver learns, about one per conflict. */
  struct LearnedClauseCounter : CaDiCaL::Learner {
    std::size_t count = 0;
    bool
    learning(int) override
    {
      ++count;
      return false; // the count is all: no literals
    }
    void
    learn(int) override
    {}
  };

  struct FanEdge {
    std::uint32_t a, b;
    std::uint32_t free;
    std::uint32_t cycle = 0;
  };
  std::vector<FanEdge> fan_;

  /** UFM preference between free triangles a and b: larger M_f (wanted by more
   * umbrellas) first, then smaller size, then triangle number. */
  bool
  preferred(std::uint32_t a, std::uint32_t b) const
  {
    const std::uint32_t ta = free_[a], tb = free_[b];
    if (indices_.absolute(ta) != indices_.absolute(tb))
      return indices_.absolute(ta) > indices_.absolute(tb);
    if (table_.size[ta] != table_.size[tb])
      return table_.size[ta] < table_.size[tb];
    return ta < tb;
  }

  bool
  inRegion(std::uint32_t v) const
  {
    return vertex_local_[v] != kNone;
  }

  bool
  build(const std::vector<std::uint32_t>& points)
  {
    region_ = points;
    for (std::uint32_t i = 0; i < points.size(); ++i)
      vertex_local_[points[i]] = i;
    free_.clear();
    fixed_.clear();
    for (const std::uint32_t v : points)
      for (std::uint32_t s = table_.vertex_offsets[v]; s < table_.vertex_offsets[v + 1];
           ++s) {
        const std::uint32_t t = table_.vertex_triangles[s];
        if (triangle_local_[t] != kNone)
          continue;
        const std::uint32_t* c = &table_.corners[3 * t];
        if (inRegion(c[0]) && inRegion(c[1]) && inRegion(c[2])) {
          triangle_local_[t] = static_cast<std::uint32_t>(free_.size());
          free_.push_back(t);
        }
        else if (in_mesh_[t]) {
          triangle_local_[t] = kNone - 1; // fixed
          fixed_.push_back(t);
        }
      }
    if (free_.size() > limits_.sat_region_triangles)
      return false;
    fixed_median_size_ = -1.0f; // measured when a tube is first asked about

    // Local edges: both endpoints in the region.
    edges_.clear();
    auto local_edge = [&](std::uint32_t e) {
      if (edge_local_[e] == kNone) {
        edge_local_[e] = static_cast<std::uint32_t>(edges_.size());
        edges_.push_back(e);
      }
      return edge_local_[e];
    };
    free_edges_.resize(3 * free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i)
      for (int j = 0; j < 3; ++j)
        free_edges_[3 * i + j] = local_edge(table_.triangle_edges[3 * free_[i] + j]);
    std::vector<std::uint32_t> fixed_edges;
    for (const std::uint32_t t : fixed_)
      for (int j = 0; j < 3; ++j) {
        const std::uint32_t e = table_.triangle_edges[3 * t + j];
        if (inRegion(table_.edge_vertices[2 * e]) &&
            inRegion(table_.edge_vertices[2 * e + 1]))
          fixed_edges.push_back(local_edge(e));
      }
    const std::size_t edge_count = edges_.size();
    count_.assign(edge_count, 0);
    for (const std::uint32_t e : fixed_edges)
      ++count_[e];
    undecided_.assign(edge_count, 0);

    // Edge -> free triangles, each list in UFM preference order.
    edge_offsets_.assign(edge_count + 1, 0);
    for (const std::uint32_t e : free_edges_)
      ++edge_offsets_[e + 1];
    std::partial_sum(edge_offsets_.begin(), edge_offsets_.end(), edge_offsets_.begin());
    edge_free_.resize(free_edges_.size());
    {
      std::vector<std::uint32_t> fill(edge_offsets_.begin(), edge_offsets_.end() - 1);
      for (std::size_t i = 0; i < free_.size(); ++i)
        for (int j = 0; j < 3; ++j)
          edge_free_[fill[free_edges_[3 * i + j]]++] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t e = 0; e < edge_count; ++e) {
      std::sort(edge_free_.begin() + edge_offsets_[e],
                edge_free_.begin() + edge_offsets_[e + 1],
                [this](std::uint32_t a, std::uint32_t b) { return preferred(a, b); });
      undecided_[e] = edge_offsets_[e + 1] - edge_offsets_[e];
    }

    // Per region point: fixed triangles at it, free triangles at it.
    const std::size_t n = points.size();
    fixed_at_.assign(n, 0);
    chosen_at_.assign(n, 0);
    undecided_at_.assign(n, 0);
    point_fixed_offsets_.assign(n + 1, 0);
    point_free_offsets_.assign(n + 1, 0);
    for (const std::uint32_t t : fixed_)
      for (int k = 0; k < 3; ++k)
        if (inRegion(table_.corners[3 * t + k]))
          ++point_fixed_offsets_[vertex_local_[table_.corners[3 * t + k]] + 1];
    for (const std::uint32_t t : free_)
      for (int k = 0; k < 3; ++k)
        ++point_free_offsets_[vertex_local_[table_.corners[3 * t + k]] + 1];
    std::partial_sum(point_fixed_offsets_.begin(),
                     point_fixed_offsets_.end(),
                     point_fixed_offsets_.begin());
    std::partial_sum(point_free_offsets_.begin(),
                     point_free_offsets_.end(),
                     point_free_offsets_.begin());
    point_fixed_.resize(point_fixed_offsets_[n]);
    point_free_.resize(point_free_offsets_[n]);
    {
      std::vector<std::uint32_t> fill(point_fixed_offsets_.begin(),
                                      point_fixed_offsets_.end() - 1);
      for (const std::uint32_t t : fixed_)
        for (int k = 0; k < 3; ++k)
          if (inRegion(table_.corners[3 * t + k]))
            point_fixed_[fill[vertex_local_[table_.corners[3 * t + k]]]++] = t;
      std::vector<std::uint32_t> fill_free(point_free_offsets_.begin(),
                                           point_free_offsets_.end() - 1);
      for (std::size_t i = 0; i < free_.size(); ++i)
        for (int k = 0; k < 3; ++k)
          point_free_[fill_free[vertex_local_[table_.corners[3 * free_[i] + k]]]++] =
              static_cast<std::uint32_t>(i);
    }
    for (std::size_t p = 0; p < n; ++p) {
      fixed_at_[p] = point_fixed_offsets_[p + 1] - point_fixed_offsets_[p];
      undecided_at_[p] = point_free_offsets_[p + 1] - point_free_offsets_[p];
    }

    decision_.assign(free_.size(), undecided);
    trail_.clear();
    open_position_.assign(edge_count, kNone);
    open_.clear();
    for (std::uint32_t e = 0; e < edge_count; ++e)
      updateOpen(e);
    return true;
  }

  void
  clear(const std::vector<std::uint32_t>& points)
  {
    for (const std::uint32_t v : points)
      vertex_local_[v] = kNone;
    for (const std::uint32_t t : free_)
      triangle_local_[t] = kNone;
    for (const std::uint32_t t : fixed_)
      triangle_local_[t] = kNone;
    for (const std::uint32_t e : edges_)
      edge_local_[e] = kNone;
  }

  /** Keeps open_ = the edges in exactly one triangle (the front to close). */
  void
  updateOpen(std::uint32_t e)
  {
    const bool open = count_[e] == 1;
    if (open && open_position_[e] == kNone) {
      open_position_[e] = static_cast<std::uint32_t>(open_.size());
      open_.push_back(e);
    }
    else if (!open && open_position_[e] != kNone) {
      const std::uint32_t last = open_.back();
      open_[open_position_[e]] = last;
      open_position_[last] = open_position_[e];
      open_.pop_back();
      open_position_[e] = kNone;
    }
  }

  std::uint32_t
  localPoint(std::uint32_t i, int k) const
  {
    return vertex_local_[table_.corners[3 * free_[i] + k]];
  }

  bool
  pointStillPossible(std::uint32_t p) const
  {
    return fixed_at_[p] + chosen_at_[p] + undecided_at_[p] > 0;
  }

  bool
  exclude(std::uint32_t i)
  {
    decision_[i] = excluded;
    trail_.push_back(i);
    bool feasible = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = localPoint(i, k);
      --undecided_at_[p];
      feasible = feasible && pointStillPossible(p);
    }
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = free_edges_[3 * i + j];
      --undecided_[e];
      feasible = feasible && !(count_[e] == 1 && undecided_[e] == 0);
    }
    return feasible;
  }

  bool
  choose(std::uint32_t i)
  {
    ++nodes_;
    ++total_nodes_;
    decision_[i] = chosen;
    trail_.push_back(i);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = localPoint(i, k);
      --undecided_at_[p];
      ++chosen_at_[p];
    }
    bool feasible = true;
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = free_edges_[3 * i + j];
      --undecided_[e];
      ++count_[e];
      updateOpen(e);
      feasible = feasible && count_[e] <= 2;
    }
    if (!feasible)
      return false;
    // An edge in two triangles takes no more.
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t e = free_edges_[3 * i + j];
      if (count_[e] != 2)
        continue;
      for (std::uint32_t a = edge_offsets_[e]; a < edge_offsets_[e + 1]; ++a)
        if (decision_[edge_free_[a]] == undecided && !exclude(edge_free_[a]))
          return false;
    }
    for (int k = 0; k < 3; ++k)
      if (!closePointIfComplete(localPoint(i, k)))
        return false;
    return true;
  }

  void
  undo(std::size_t mark)
  {
    while (trail_.size() > mark) {
      const std::uint32_t i = trail_.back();
      trail_.pop_back();
      const bool was_chosen = decision_[i] == chosen;
      decision_[i] = undecided;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t p = localPoint(i, k);
        ++undecided_at_[p];
        if (was_chosen)
          --chosen_at_[p];
      }
      for (int j = 0; j < 3; ++j) {
        const std::uint32_t e = free_edges_[3 * i + j];
        ++undecided_[e];
        if (was_chosen) {
          --count_[e];
          updateOpen(e);
        }
      }
    }
  }

  /** Excludes the free triangles ClosingLimits::allowed_triangle rejects; false when
   * the region then has no solution. */
  bool
  excludeDisallowed()
  {
    if (!limits_.allowed_triangle)
      return true;
    for (std::uint32_t i = 0; i < free_.size(); ++i)
      if (!limits_.allowed_triangle(free_[i]) && !exclude(i))
        return false;
    return true;
  }

  /** Excludes the free triangles on edges the fixed triangles already close. */
  bool
  propagateFixed()
  {
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (count_[e] > 2)
        return false;
      if (count_[e] == 1 && undecided_[e] == 0)
        return false;
      if (count_[e] == 2)
        for (std::uint32_t a = edge_offsets_[e]; a < edge_offsets_[e + 1]; ++a)
          if (decision_[edge_free_[a]] == undecided && !exclude(edge_free_[a]))
            return false;
    }
    for (std::uint32_t p = 0; p < region_.size(); ++p)
      if (!pointStillPossible(p) || !closePointIfComplete(p))
        return false;
    return true;
  }

  /** The link of region point p: fixed triangles and chosen free ones. */
  void
  collectLink(std::uint32_t p)
  {
    const std::uint32_t v = region_[p];
    link_.clear();
    std::uint32_t a, b;
    for (std::uint32_t i = point_fixed_offsets_[p]; i < point_fixed_offsets_[p + 1];
         ++i) {
      table_.otherCorners(point_fixed_[i], v, a, b);
      link_.emplace_back(a, b);
    }
    for (std::uint32_t i = point_free_offsets_[p]; i < point_free_offsets_[p + 1]; ++i)
      if (decision_[point_free_[i]] == chosen) {
        table_.otherCorners(free_[point_free_[i]], v, a, b);
        link_.emplace_back(a, b);
      }
  }

  /** When p's triangles close into cycles, p takes no more triangles: one cycle and it
   * is done (the rest at p are excluded), more than one and this branch fails. */
  bool
  closePointIfComplete(std::uint32_t p)
  {
    if (chosen_at_[p] + fixed_at_[p] < 3)
      return true;
    collectLink(p);
    ends_.clear();
    for (const auto& edge : link_) {
      ends_.push_back(edge.first);
      ends_.push_back(edge.second);
    }
    std::sort(ends_.begin(), ends_.end());
    for (std::size_t i = 0; i < ends_.size(); i += 2)
      if (ends_[i] != ends_[i + 1])
        return true; // a node of degree 1: p's fan is still open
    if (!isOneCycle(link_, ends_))
      return false;
    for (std::uint32_t i = point_free_offsets_[p]; i < point_free_offsets_[p + 1]; ++i)
      if (decision_[point_free_[i]] == undecided && !exclude(point_free_[i]))
        return false;
    return true;
  }

  bool
  everyPointIsADisc()
  {
    for (std::uint32_t p = 0; p < region_.size(); ++p) {
      collectLink(p);
      if (!isOneCycle(link_, ends_))
        return false;
    }
    return true;
  }

  bool
  search()
  {
    if (nodes_ > limits_.sat_search_nodes || total_nodes_ > total_node_budget_) {
      aborted_ = true;
      return false;
    }
    // The open edge with the fewest ways to close it (first fail); ties: lowest edge.
    std::uint32_t best = kNone;
    for (const std::uint32_t e : open_)
      if (best == kNone || undecided_[e] < undecided_[best] ||
          (undecided_[e] == undecided_[best] && e < best))
        best = e;
    if (best != kNone) {
      if (undecided_[best] == 0)
        return false;
      return branch(&edge_free_[edge_offsets_[best]],
                    &edge_free_[edge_offsets_[best + 1]]);
    }
    // No open edge. A point without any triangle yet (a region with no fixed
    // triangles, say: a whole small object) seeds a new front from its candidates.
    for (std::uint32_t p = 0; p < region_.size(); ++p)
      if (fixed_at_[p] + chosen_at_[p] == 0) {
        std::vector<std::uint32_t> seeds(&point_free_[point_free_offsets_[p]],
                                         &point_free_[point_free_offsets_[p + 1]]);
        std::sort(seeds.begin(), seeds.end(), [this](std::uint32_t a, std::uint32_t b) {
          return preferred(a, b);
        });
        return branch(seeds.data(), seeds.data() + seeds.size());
      }
    // A complete fill is checked whole (every point's link, then the patch's
    // topology): that work is charged to the budget, or a region with many complete
    // fills that all fail the check (cospherical grids) runs far past it.
    const std::size_t leaf_work = region_.size() + fixed_.size() + trail_.size();
    nodes_ += leaf_work;
    total_nodes_ += leaf_work;
    return everyPointIsADisc() && closesLikeAHole();
  }

  /** Whether the chosen triangles close the region as a hole is closed: each piece of
   * the surface that the triangles at the region's points make (fixed and chosen) must
   * have genus 0 (at most ClosingLimits::allowed_genus) unless it is a whole closed
   * surface, and no piece may be a closed bubble of chosen triangles only, apart from
   * the fixed surface (unless the region has no fixed triangle: a small object of its
   * own), and no piece with two rims or more may be a tube (isTube). A hole is filled
   * by a disc; a tube across it, or a separate bubble, would add what the cloud does
   * not show. When
   * \a cuts is given, each offending piece gets its chosen triangles listed there, as
   * one set not to choose together again. */
  bool
  closesLikeAHole(std::vector<std::vector<std::uint32_t>>* cuts = nullptr)
  {
    patch_.clear();
    patch_free_.clear();
    for (const std::uint32_t t : fixed_) {
      patch_.push_back({table_.corners[3 * t],
                        table_.corners[3 * t + 1],
                        table_.corners[3 * t + 2]});
      patch_free_.push_back(kNone);
    }
    for (std::uint32_t i = 0; i < free_.size(); ++i)
      if (decision_[i] == chosen) {
        const std::uint32_t t = free_[i];
        patch_.push_back({table_.corners[3 * t],
                          table_.corners[3 * t + 1],
                          table_.corners[3 * t + 2]});
        patch_free_.push_back(i);
      }
    const PatchTopology topology = patchTopology(patch_);
    std::vector<std::uint8_t> has_fixed(topology.components, 0);
    for (std::size_t q = 0; q < fixed_.size(); ++q)
      has_fixed[topology.component[q]] = 1;
    bool none = true;
    for (std::size_t c = 0; c < topology.components; ++c) {
      const bool closed = topology.component_loops[c] == 0;
      const bool handle =
          !closed && exceedsGenus(topology.component_genus[c], limits_.allowed_genus);
      const bool bubble = closed && ((!has_fixed[c] && !fixed_.empty()) ||
                                     !limits_.allow_closed_pieces);
      if (!handle && !bubble && !isTube(topology, c))
        continue;
      none = false;
      if (!cuts)
        return false;
      cuts->emplace_back();
      for (std::size_t q = 0; q < patch_.size(); ++q)
        if (topology.component[q] == c && patch_free_[q] != kNone)
          cuts->back().push_back(patch_free_[q]);
    }
    return none;
  }

  /** Whether piece \a c of the patch, where no handle is allowed, has two boundary
   * loops or more and joins them by a chosen triangle far larger than the surface about
   * the region (kTubeSizeRatio): a tube across the empty space between two holes,
   * through a notch, say. Its genus is 0 as a band's around a thin handle is, but where
   * the two rims belong to one surface it adds a handle that no point shows. */
  bool
  isTube(const PatchTopology& topology, std::size_t c)
  {
    if (limits_.allowed_genus > 0 || topology.component_loops[c] < 2)
      return false;
    // The size of the surface about the region, once per region: few regions ever
    // have a piece with two rims.
    if (fixed_median_size_ < 0.0f)
      fixed_median_size_ = medianTriangleSizeOf(table_, fixed_);
    if (!(fixed_median_size_ > 0.0f))
      return false;
    const double limit = kTubeSizeRatio * static_cast<double>(fixed_median_size_);
    for (std::size_t q = 0; q < patch_.size(); ++q) {
      if (topology.component[q] != c || patch_free_[q] == kNone)
        continue;
      // A flat triangle's size is infinite, which says nothing of its extent.
      const float size = table_.size[free_[patch_free_[q]]];
      if (std::isfinite(size) && static_cast<double>(size) > limit)
        return true;
    }
    return false;
  }

  /** Tries each undecided candidate in [begin, end) in turn, excluding it once its
   * branch failed. The range must not change while the search runs (it does not:
   * edge lists are fixed, seeds are the caller's). */
  bool
  branch(const std::uint32_t* begin, const std::uint32_t* end)
  {
    for (const std::uint32_t* candidate = begin; candidate != end; ++candidate) {
      const std::uint32_t i = *candidate;
      if (decision_[i] != undecided)
        continue;
      const std::size_t mark = trail_.size();
      if (choose(i) && search())
        return true;
      undo(mark);
      if (aborted_ || !exclude(i))
        return false;
    }
    return false;
  }

  void
  apply(std::size_t& added, std::size_t& removed)
  {
    for (std::size_t i = 0; i < free_.size(); ++i) {
      const std::uint8_t now = decision_[i] == chosen ? 1 : 0;
      if (now && !in_mesh_[free_[i]])
        ++added;
      if (!now && in_mesh_[free_[i]])
        ++removed;
      in_mesh_[free_[i]] = now;
    }
  }

  const TriangleTable& table_;
  const MatchingIndices& indices_;
  std::vector<std::uint8_t>& in_mesh_;
  const ClosingLimits& limits_;

  // Global maps to local numbers, kNone outside the current region. Huge pages
  // (large_array.h): 60 MB at a million points, fresh at every closing pass.
  LargeArray<std::uint32_t> vertex_local_;
  LargeArray<std::uint32_t> triangle_local_;
  LargeArray<std::uint32_t> edge_local_;

  std::vector<std::uint32_t> region_;
  std::vector<std::uint32_t> free_;       ///< triangles with every corner in the region
  std::vector<std::uint32_t> fixed_;      ///< mesh triangles with a corner outside it
  std::vector<std::uint32_t> edges_;      ///< local edge -> global edge
  std::vector<std::uint32_t> free_edges_; ///< 3 local edges per free triangle
  std::vector<std::uint8_t> count_;       ///< triangles on each edge: fixed + chosen
  std::vector<std::uint32_t> undecided_;  ///< undecided free triangles on each edge
  std::vector<std::uint32_t> edge_offsets_;
  std::vector<std::uint32_t> edge_free_;
  std::vector<std::uint32_t> fixed_at_, chosen_at_, undecided_at_;
  std::vector<std::uint32_t> point_fixed_offsets_, point_fixed_;
  std::vector<std::uint32_t> point_free_offsets_, point_free_;
  std::vector<std::uint8_t> decision_;
  std::vector<std::uint32_t> trail_;
  std::vector<std::uint32_t> open_;
  std::vector<std::uint32_t> open_position_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link_;
  std::vector<std::uint32_t> ends_;
  std::vector<std::array<std::uint32_t, 3>> patch_;
  std::vector<std::uint32_t> patch_free_; ///< per patch triangle: free index or kNone
  /** Median size of the region's fixed triangles; -1 until isTube needs it. */
  float fixed_median_size_ = -1.0f;
  std::vector<std::vector<std::uint32_t>> shape_cuts_;
  std::size_t nodes_ = 0;
  std::size_t total_nodes_ = 0; ///< over all regions: bounds the whole closing
  std::size_t total_node_budget_;
  bool aborted_ = false;
  std::size_t sat_rounds_used_ = 0; ///< over all regions: bounds the whole closing
  std::size_t sat_conflicts_left_;  ///< over all regions: bounds the whole closing
};

/** Closing over one mesh: each cluster of open points solved as one region. */
class HoleCloser {
 public:
  HoleCloser(const TriangleTable& table,
             const MatchingIndices& indices,
             std::vector<std::uint8_t>& in_mesh,
             const ClosingLimits& limits,
             ClosingReport& report,
             const StageProgress& progress,
             unsigned int threads)
  : table_(table)
  , in_mesh_(in_mesh)
  , limits_(limits)
  , report_(report)
  , progress_(progress)
  , solver_(table, indices, in_mesh, limits)
  , bad_(table.vertex_count, 0)
  , mark_(table.vertex_count, 0)
  , indices_(indices)
  , threads_(threads)
  {}

  /** recloseRegions. */
  std::vector<std::uint8_t>
  reclose(const std::vector<std::vector<std::uint32_t>>& regions, int growth)
  {
    std::vector<std::uint8_t> solved(regions.size(), 0);
    small_.assign(table_.vertex_count, 0);
    std::vector<std::uint32_t> region;
    for (std::size_t r = 0; r < regions.size(); ++r) {
      region = regions[r];
      std::sort(region.begin(), region.end());
      for (int step = 0; step <= growth; ++step) {
        RegionSolver::Result result;
        if (trySolve(region, result)) {
          solved[r] = 1;
          break;
        }
        if (result == RegionSolver::Result::too_large || step == growth)
          break;
        const std::size_t before = region.size();
        growRegion(region, true);
        if (region.size() == before)
          break;
      }
    }
    return solved;
  }

  void
  run()
  {
    const std::uint32_t n = table_.vertex_count;
    // Small closed pieces beside the surface (a tetrahedron's four faces all matched,
    // say) hold points that the surface needs: their points count as open, so their
    // triangles are free to go in the region that takes them.
    std::size_t bad_before = 0;
    {
      SurfacePoints surface = surfacePoints(table_, in_mesh_, threads_);
      report_.small_component_points = surface.small_count;
      for (std::uint32_t v = 0; v < n; ++v) {
        bad_[v] = !surface.closed[v] || surface.small[v] ? 1 : 0;
        bad_before += bad_[v];
      }
      small_ = std::move(surface.small);
    }
    if (bad_before > 0) {
      closeClusters();
      // Only the points of regions change, and solved regions are closed: what stays
      // open is among the points still marked.
      const SurfacePoints surface = surfacePoints(table_, in_mesh_, threads_);
      for (std::uint32_t v = 0; v < n; ++v)
        report_.unclosed_points += bad_[v] && !surface.closed[v] ? 1 : 0;
      report_.small_component_points_left = surface.small_count;
    }
    const std::size_t bad_after =
        report_.unclosed_points + report_.small_component_points_left;
    report_.closed_points = bad_before > bad_after ? bad_before - bad_after : 0;
  }

 private:
  bool
  trySolve(const std::vector<std::uint32_t>& region, RegionSolver::Result& result)
  {
    report_.largest_region = std::max(report_.largest_region, region.size());
    std::size_t added = 0, removed = 0;
    result = solver_.solve(region, added, removed);
    if (result != RegionSolver::Result::solved)
      return false;
    report_.added_triangles += added;
    report_.removed_triangles += removed;
    for (const std::uint32_t v : region)
      bad_[v] = 0;
    return true;
  }

  /** Adds to \a region the corners of the triangles at its points: mesh triangles only
   * (the ring around a hole) or all Delaunay triangles. A point without mesh triangles
   * and without a Delaunay triangle inside the region has no ring and no way to a
   * solution: it gets its Delaunay neighbours either way. A point of a small closed
   * piece gets those of its near Delaunay triangles (see isNearOtherPoints) as well:
   * its mesh ring is the piece, and the surface it must join is reached over Delaunay
   * edges only (the near ones: the long ones cross the volume to far points). */
  void
  growRegion(std::vector<std::uint32_t>& region, bool mesh_only)
  {
    for (const std::uint32_t v : region)
      mark_[v] = 1;
    const std::size_t count = region.size();
    if (mesh_only) {
      appendDelaunayNeighbours(region, count, [this](std::uint32_t v) {
        return !hasMeshTriangle(v) && !hasTriangleInRegion(v);
      });
      appendDelaunayNeighbours(
          region,
          count,
          [this](std::uint32_t v) { return small_[v] != 0; },
          kNearSizeFactor * typicalSize());
    }
    appendTriangleNeighbours(
        table_, mesh_only ? &in_mesh_ : nullptr, count, region, mark_);
    for (const std::uint32_t v : region)
      mark_[v] = 0;
    std::sort(region.begin(), region.end());
  }

  /** Appends to \a region the corners of the Delaunay triangles of at most \a max_size
   * at those of its first \a count points that \a take (tested before any is added). */
  template <class Take>
  void
  appendDelaunayNeighbours(std::vector<std::uint32_t>& region,
                           std::size_t count,
                           Take take,
                           float max_size = std::numeric_limits<float>::infinity())
  {
    sources_.clear();
    for (std::size_t i = 0; i < count; ++i)
      if (take(region[i]))
        sources_.push_back(region[i]);
    const std::size_t sources = sources_.size();
    appendTriangleNeighbours(table_, nullptr, sources, sources_, mark_, max_size);
    region.insert(region.end(), sources_.begin() + sources, sources_.end());
  }

  /** Whether \a test(t, beyond) holds for a Delaunay triangle t at a point of \a
   * region, beyond telling whether t has a corner outside the region. */
  template <class Test>
  bool
  anyTriangleAt(const std::vector<std::uint32_t>& region, Test test)
  {
    for (const std::uint32_t v : region)
      mark_[v] = 1;
    bool found = false;
    for (std::size_t i = 0; i < region.size() && !found; ++i) {
      const std::uint32_t v = region[i];
      for (std::uint32_t s = table_.vertex_offsets[v];
           s < table_.vertex_offsets[v + 1] && !found;
           ++s) {
        const std::uint32_t t = table_.vertex_triangles[s];
        const std::uint32_t* c = &table_.corners[3 * t];
        found = test(t, !(mark_[c[0]] && mark_[c[1]] && mark_[c[2]]));
      }
    }
    for (const std::uint32_t v : region)
      mark_[v] = 0;
    return found;
  }

  /** Whether a mesh triangle at a point of \a region has a corner beyond it. */
  bool
  meetsTheSurface(const std::vector<std::uint32_t>& region)
  {
    return anyTriangleAt(
        region, [this](std::uint32_t t, bool beyond) { return beyond && in_mesh_[t]; });
  }

  /** The median size of the matched triangles, computed once. */
  float
  typicalSize()
  {
    if (typical_size_ < 0.0f)
      typical_size_ = medianTriangleSize(table_, [this](std::size_t t) {
        return indices_.absolute(static_cast<std::uint32_t>(t)) == 3;
      });
    return typical_size_;
  }

  /** Whether a Delaunay triangle from \a region to a point beyond it is near: at most
   * kNearSizeFactor times the typical size. */
  bool
  isNearOtherPoints(const std::vector<std::uint32_t>& region)
  {
    const float limit = kNearSizeFactor * typicalSize();
    return anyTriangleAt(region, [this, limit](std::uint32_t t, bool beyond) {
      return beyond && table_.size[t] <= limit;
    });
  }

  /** Whether a Delaunay triangle at v has all its corners marked (in the region). */
  bool
  hasTriangleInRegion(std::uint32_t v) const
  {
    for (std::uint32_t s = table_.vertex_offsets[v]; s < table_.vertex_offsets[v + 1];
         ++s) {
      const std::uint32_t* c = &table_.corners[3 * table_.vertex_triangles[s]];
      if (mark_[c[0]] && mark_[c[1]] && mark_[c[2]])
        return true;
    }
    return false;
  }

  bool
  hasMeshTriangle(std::uint32_t v) const
  {
    for (std::uint32_t s = table_.vertex_offsets[v]; s < table_.vertex_offsets[v + 1];
         ++s)
      if (in_mesh_[table_.vertex_triangles[s]])
        return true;
    return false;
  }

  /** The piece of open points around \a seed, breadth first over Delaunay edges, of at
   * most ClosingLimits::piece_points points (a ball around the seed), ascending. Points
   * beyond the cap stay unseen, to seed further pieces. */
  void
  collectPiece(std::uint32_t seed,
               std::vector<std::uint8_t>& seen,
               std::vector<std::uint32_t>& queue,
               std::vector<std::uint32_t>& region)
  {
    region.clear();
    queue.assign(1, seed);
    seen[seed] = 1;
    for (std::size_t next = 0; next < queue.size(); ++next) {
      const std::uint32_t v = queue[next];
      if (region.size() >= limits_.piece_points) {
        seen[v] = 0;
        continue;
      }
      region.push_back(v);
      for (std::uint32_t s = table_.vertex_offsets[v]; s < table_.vertex_offsets[v + 1];
           ++s)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t w = table_.corners[3 * table_.vertex_triangles[s] + k];
          if (bad_[w] && !seen[w]) {
            seen[w] = 1;
            queue.push_back(w);
          }
        }
    }
    std::sort(region.begin(), region.end());
  }

  /** Solves \a region, growing it by rings of mesh neighbours (Delaunay neighbours
   * where it has none) while it has no solution; returns whether it was solved. */
  bool
  closeRegion(std::vector<std::uint32_t>& region)
  {
    // A cluster that meets no mesh triangle beyond it (a small closed piece on its own)
    // could only be solved as a piece of its own again: when it is near other points
    // (a Delaunay triangle to them of a typical size), it first grows over its Delaunay
    // neighbours until it meets the surface around it. Far outliers closed among
    // themselves stay a piece of their own, which the statistics report.
    for (int step = 0; step < limits_.growth_steps && !meetsTheSurface(region) &&
                       isNearOtherPoints(region);
         ++step) {
      const std::size_t before = region.size();
      growRegion(region, false);
      if (region.size() == before)
        break;
    }
    for (int step = 0; step <= limits_.growth_steps; ++step) {
      RegionSolver::Result result;
      if (trySolve(region, result))
        return true;
      if (result == RegionSolver::Result::too_large || step == limits_.growth_steps)
        return false;
      const std::size_t before = region.size();
      growRegion(region, true);
      if (region.size() == before)
        growRegion(region, false);
      if (region.size() == before)
        return false;
    }
    return false;
  }

  /** Each cluster of open points (connected by Delaunay edges) as one region, in pieces
   * where it is larger than the cap. */
  void
  closeClusters()
  {
    const std::uint32_t n = table_.vertex_count;
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> region, queue;
    // Pieces leave points of their cluster unseen, possibly below the seed: sweep again
    // until every open point was in a region.
    for (bool swept_all = false; !swept_all;) {
      swept_all = true;
      for (std::uint32_t seed = 0; seed < n; ++seed) {
        if (!bad_[seed] || seen[seed])
          continue;
        swept_all = false;
        if (progress_ && !progress_(static_cast<double>(seed) / static_cast<double>(n)))
          return;
        collectPiece(seed, seen, queue, region);
        ++report_.regions;
        if (closeRegion(region))
          ++report_.closed_regions;
        else
          ++report_.unclosed_regions;
      }
    }
  }

  const TriangleTable& table_;
  std::vector<std::uint8_t>& in_mesh_;
  const ClosingLimits& limits_;
  ClosingReport& report_;
  const StageProgress& progress_;
  RegionSolver solver_;
  std::vector<std::uint8_t> bad_;   ///< not (yet) a closed disc
  std::vector<std::uint8_t> mark_;  ///< scratch of growRegion
  std::vector<std::uint8_t> small_; ///< on a small closed piece when the closing began
  std::vector<std::uint32_t> sources_; ///< scratch of appendDelaunayNeighbours
  const MatchingIndices& indices_;
  float typical_size_ = -1.0f; ///< median size of the matched triangles; -1: not yet
  unsigned int threads_;
};

} // namespace

ClosingReport
closeHoles(const TriangleTable& table,
           const MatchingIndices& indices,
           std::vector<std::uint8_t>& in_mesh,
           const ClosingLimits& limits,
           const StageProgress& progress,
           unsigned int threads)
{
  ClosingReport report;
  HoleCloser(table, indices, in_mesh, limits, report, progress, threads).run();
  return report;
}

std::vector<std::uint8_t>
recloseRegions(const TriangleTable& table,
               const MatchingIndices& indices,
               std::vector<std::uint8_t>& in_mesh,
               const std::vector<std::vector<std::uint32_t>>& regions,
               const ClosingLimits& limits,
               int growth,
               std::size_t& added,
               std::size_t& removed)
{
  ClosingReport report;
  const StageProgress no_progress;
  std::vector<std::uint8_t> solved =
      HoleCloser(table, indices, in_mesh, limits, report, no_progress, 1)
          .reclose(regions, growth);
  added += report.added_triangles;
  removed += report.removed_triangles;
  return solved;
}

} // namespace pcl_ufm
