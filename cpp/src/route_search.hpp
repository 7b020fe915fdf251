#pragma once
// Internals of the route planner: the request's graph as directed adjacency, the leg times
// between the nodes a route can reach, the priority-vector decoder and the local search. Not
// public.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "auvplan/detail/random.hpp"
#include "auvplan/graph.hpp"
#include "auvplan/route_planner.hpp"
#include "leg_times.hpp"

namespace auvplan::detail {

/// Why no route fits a request whose fastest start -> target time is shortest_time.
std::string no_route_message(const RouteRequest& request, double shortest_time);
/// Sets a route's expected_leg_times and time from its nodes (the request's edge times).
void set_route_legs(const OperatingGraph& graph, const RouteRequest& request, Route& route);

/// A walk on the graph with its time and score.
struct Walk {
    std::vector<int> nodes;
    double time = 0.0;
    double score = 0.0;
};

class RouteContext {
public:
    RouteContext(const OperatingGraph& graph, const RouteRequest& request, RouteObjective objective);

    int n_nodes() const { return n_; }
    double budget() const { return budget_; }
    int start() const { return start_; }
    int target() const { return target_; }
    /// Fastest time from the start to every node and from every node to the target.
    const std::vector<double>& from_start() const { return from_start_; }
    const std::vector<double>& to_target() const { return to_target_; }
    /// Nodes that can lie on a route within the budget: from_start + to_target <= budget.
    const std::vector<int>& reachable() const { return reachable_; }

    /// The priority-vector decoder (the paper's): from the start, always step along the unused
    /// edge of highest value among those that keep the target reachable within the budget: the
    /// head's priority (+ 0.1) per second of the step, a hundredth of that when the head has
    /// nothing left to collect (or is the target). When no step is left, close the walk by
    /// the fastest path to the target on unused edges, backing up when there is none. priority
    /// is indexed by position in reachable().
    Walk decode(const Eigen::VectorXd& priority) const;

    /// Improves a walk in place by insertion, exchange, removal-and-reinsertion and 2-opt of its
    /// stops (the walk's distinct nodes, joined by fastest paths), keeping it valid and within the
    /// budget; `rounds` passes, or until nothing improves when rounds < 0. Insertion ranks nodes
    /// by score / detour^detour_exponent; the tabu nodes are left out of its first pass.
    /// focus, when given: only the moves next to these nodes are tried at first (the places a
    /// kick changed), then next to every node a kept move touched ("don't look" marks): a kick
    /// costs what it changed, not the whole route. Insertion always tries the whole route.
    void improve(Walk& walk, int rounds, double detour_exponent = 1.0, const std::vector<int>& tabu = {},
                 const std::vector<int>* focus = nullptr) const;

    /// Iterated local search from a walk: `kicks` times, remove some random stops from the best
    /// walk so far, search fully, keep the result when better. Deterministic per seed.
    /// on_better, when given, is told each better walk.
    /// The first search inserts with `greed` as improve()'s detour_exponent.
    void perturb_and_improve(Walk& walk, int kicks, std::uint64_t seed,
                             const std::function<void(const Walk&)>& on_better = nullptr, double greed = 1.0) const;
    /// A kick of the iterated local search: `kicked` is `current` with some of its stops removed
    /// (a run or scattered, 1 .. max(3, 15 %, at most 12) of them; now and then a run of 20-60 %),
    /// `removed` those stops, `focus` the ends of the steps the kick made. With `jumps`, after a
    /// long run's removal and after a tenth of the others, a jump: see jump(). false when the
    /// remaining stops do not make a walk within the budget (the kick is skipped).
    bool kick(const Walk& current, Rng& rng, Walk& kicked, std::vector<int>& removed, std::vector<int>& focus,
              bool jumps = true) const;
    /// The greed of a refill after a kick, drawn from rng (improve()'s detour_exponent).
    static double refill_greed(Rng& rng);

    /// Nodes whose scores this search must not count (excluded[v] != 0: another vehicle of a
    /// fleet collects them); the others get their own scores back. A walk scored before must be
    /// rescored.
    void exclude(const std::vector<char>& excluded);
    /// A node's score as this search counts it (0 when collected or excluded).
    double score(int v) const { return score_[static_cast<std::size_t>(v)]; }
    /// A node's score before exclusion (0 when collected).
    double own_score(int v) const { return own_score_[static_cast<std::size_t>(v)]; }
    /// The walk's stops (its distinct nodes, start first, target last) and the walk through
    /// given stops joined by fastest paths (false when an edge would be used twice or a stop is
    /// unreachable; the budget is not checked); a leg's fastest time (inf: no path).
    std::vector<int> stops(const Walk& walk) const { return stops_of(walk); }
    bool walk_through_stops(const std::vector<int>& stops, Walk& out) const { return expand(stops, out); }
    double leg_time(int a, int b) const { return leg(a, b); }
    /// Whether the local search tries every node everywhere (few reachable nodes), and else the
    /// nodes it tries next to v: its nearest by time.
    bool scans_everything() const { return full_scan_; }
    /// Whether v can lie on a route within the budget (it is in reachable()).
    bool can_reach(int v) const { return position_[static_cast<std::size_t>(v)] >= 0; }
    const std::vector<int>& near_nodes(int v) const { return near(v); }
    /// Sets walk.score to the scores of its distinct nodes as now counted.
    void rescore(Walk& walk) const { walk.score = walk_score(walk.nodes); }

    /// The fastest start -> target walk: nothing collected on the way but what lies on it.
    Walk fastest_walk() const;
    /// The fastest walk start -> via -> target (via a neighbour of via when a round trip would
    /// take one edge twice); the fastest walk when none fits the budget.
    Walk walk_through(int via) const;

    /// The search stops at this moment (every operator asks often), returning the best walk it
    /// has; the default is never.
    void set_deadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }
    bool expired() const;

    /// Lengthens a walk towards the budget without giving up a node: replaces a step a -> b by a
    /// longer path from a to b (which may loop back through a) on edges the walk does not use,
    /// the step that gains the most time within the slack first, until no step can be lengthened.
    /// The local search joins stops by fastest paths and cannot do this; the score_fill and
    /// time_fit objectives call it last. Each search expands at most `expansions` partial paths.
    void lengthen(Walk& walk, int expansions = 20000) const;

    /// Whether no route can be better in its objective's first term: it collects every node a
    /// route can reach ("score", "score_fill"). The search stops there.
    bool collects_all(const Walk& walk) const;

    /// Lexicographic objective key: lower is better.
    bool better(const Walk& a, const Walk& b) const;
    /// A scalar cost consistent with better() for the optimisers.
    double cost(const Walk& walk) const;

private:
    /// Puts a node drawn from the reachable ones, not in `before` (the route before the kick),
    /// at its cheapest gap of `stops` when it fits (`kicked`: the walk of the stops, updated).
    void jump(std::vector<int>& stops, const std::vector<int>& before, Rng& rng, Walk& kicked) const;
    using Adjacency = std::vector<std::vector<Arc>>;
    struct Row {
        std::vector<double> time;
        std::vector<int> previous;  ///< the node before, on the fastest path
        std::vector<int> edge;      ///< the edge from it
    };
    /// Fastest times from source (forward) or to it (backwards) over the request's edges.
    void dijkstra(int source, bool backwards, Row& row) const;
    /// A leg's time (inf when there is no path) and its path, by LegTimes' rule; legs it leaves
    /// to the caller are searched here and kept.
    double leg(int a, int b) const {
        if (table_ != nullptr) return table_[static_cast<std::size_t>(a) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(b)];
        const double t = legs_->time(a, b);
        return t != LegTimes::kUnknown ? t : searched_leg(a, b).time;
    }
    bool leg_path(int a, int b, std::vector<int>& nodes, std::vector<int>& edges) const;
    struct SearchedLeg {
        double time;
        std::vector<int> nodes, edges;
    };
    const SearchedLeg& searched_leg(int a, int b) const;
    /// The nodes whose neighbourhoods the local search tries next to v.
    const std::vector<int>& near(int v) const { return legs_->near(v); }
    /// The walk through the given stops joined by fastest paths; false when an edge would be
    /// used twice or a stop is unreachable.
    bool expand(const std::vector<int>& stops, Walk& out) const;
    /// Closes a walk at the target by the fastest path on unused edges within the budget.
    bool close(Walk& walk, std::vector<int>& edges, std::vector<char>& used) const;
    /// A fresh mark value for a mark array (cleared when the values run out).
    static int next_mark(std::vector<int>& marks, int& value);
    double walk_score(const std::vector<int>& nodes) const;
    std::vector<int> stops_of(const Walk& walk) const;

    int n_, start_, target_;
    double budget_;
    RouteObjective objective_;
    std::vector<double> score_;
    std::vector<double> own_score_;  ///< score_ before exclude()
    // Shared by the copies of a context (one per planning thread): immutable.
    std::shared_ptr<const Adjacency> out_, in_;
    std::shared_ptr<const LegTimes> legs_;
    /// legs_'s table by node, or null: leg() is then one read (the local search reads legs
    /// millions of times).
    const double* table_ = nullptr;
    int n_edges_;
    std::vector<double> from_start_, to_target_;
    std::vector<int> reachable_;
    std::vector<int> position_;  ///< index of a node in reachable_, -1 when not reachable
    /// Up to kFullScan reachable nodes the local search tries every node everywhere; above, a
    /// node only next to its nearest.
    bool full_scan_;
    double tie_weight_;
    double reachable_score_ = 0.0;  ///< the scores of all reachable nodes
    std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
    // Caches and scratch marks: a copy of the context serves one thread.
    mutable std::unordered_map<std::uint64_t, SearchedLeg> searched_;
    mutable std::vector<int> node_marks_, edge_marks_, scratch_marks_, taken_marks_;
    mutable int node_mark_ = 0, edge_mark_ = 0, scratch_mark_ = 0, taken_mark_ = 0;
    mutable std::vector<double> best_detour_;
    mutable std::vector<std::size_t> best_position_;
    mutable std::vector<int> stop_index_;  ///< a stop's position in the stops being improved
    mutable std::vector<int> active_marks_;
    mutable int active_mark_ = 0;
    mutable std::vector<double> close_time_;  ///< close()'s search, reset through close_touched_
    mutable std::vector<int> close_previous_, close_via_, close_touched_;
    mutable bool expired_ = false;
};

}  // namespace auvplan::detail
