#pragma once
// Internals of the route planner: the request's graph as directed adjacency, shortest-path rows
// (computed on demand and kept), the priority-vector decoder and the local search. Not public.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "auvplan/graph.hpp"
#include "auvplan/route_planner.hpp"

namespace auvplan::detail {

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
    void improve(Walk& walk, int rounds, double detour_exponent = 1.0, const std::vector<int>& tabu = {}) const;

    /// Iterated local search from a walk: `kicks` times, remove one to three random stops from
    /// the best walk so far, search fully, keep the result when better. Deterministic per seed.
    /// out_of_time, when given, is asked before each kick.
    void perturb_and_improve(Walk& walk, int kicks, std::uint64_t seed,
                             const std::function<bool()>& out_of_time = nullptr) const;

    /// Lengthens a walk towards the budget without giving up a node: replaces a step a -> b by a
    /// longer path from a to b (which may loop back through a) on edges the walk does not use,
    /// the step that gains the most time within the slack first, until no step can be lengthened.
    /// The local search joins stops by fastest paths and cannot do this; the score_fill and
    /// time_fit objectives call it last. Each search expands at most `expansions` partial paths.
    void lengthen(Walk& walk, int expansions = 20000) const;

    /// Lexicographic objective key: lower is better.
    bool better(const Walk& a, const Walk& b) const;
    /// A scalar cost consistent with better() for the optimisers.
    double cost(const Walk& walk) const;

private:
    struct Arc {
        int to;
        int edge;
        double time;
    };
    struct Row {
        std::vector<double> time;
        std::vector<int> previous;  ///< the node before, on the fastest path
        std::vector<int> edge;      ///< the edge from it
    };
    /// Fastest times from u (forward) or to u (reverse) over the request's edges.
    const Row& forward(int u) const;
    const Row& reverse(int u) const;
    void dijkstra(int source, bool reverse, Row& row) const;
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
    std::vector<std::vector<Arc>> out_, in_;
    int n_edges_;
    std::vector<double> from_start_, to_target_;
    std::vector<int> reachable_;
    std::vector<int> position_;  ///< index of a node in reachable_, -1 when not reachable
    /// On large graphs (more reachable nodes than kFullScan), each reachable node's nearest
    /// reachable nodes: the local search tries a node only next to these. Empty otherwise.
    std::vector<std::vector<int>> near_;
    double tie_weight_;
    // Caches and scratch marks: a context serves one planning call on one thread.
    mutable std::vector<std::unique_ptr<Row>> forward_, reverse_;
    mutable std::vector<int> node_marks_, edge_marks_, scratch_marks_;
    mutable int node_mark_ = 0, edge_mark_ = 0, scratch_mark_ = 0;
    mutable std::vector<double> best_detour_;
    mutable std::vector<std::size_t> best_position_;
};

}  // namespace auvplan::detail
