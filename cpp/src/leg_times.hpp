#pragma once
// The times of the legs a route is made of, between the nodes a route can reach. Not public.
//
// A leg a -> b takes the fastest path over the request's edges when b is among the `near`
// nearest nodes of a by time (a bounded Dijkstra from every node finds them: n log n in all,
// where full rows were n² in time and memory and a 10 000-waypoint survey line took gigabytes),
// the direct edge when there is one, and otherwise the fastest path found by a search of its own
// (the caller's, see RouteContext). The rule does not depend on what was asked before, so every
// leg has one time and one path. Up to kDense reachable nodes all legs' times are kept in a
// dense table (the local search looks legs up millions of times; the third rule's by a full
// search per row, while those searches are cheap: see kDenseAlways). Immutable after
// construction: planning threads share one.
#include <cstddef>
#include <limits>
#include <vector>

namespace auvplan::detail {

/// A directed edge of the request: to its head, its index in the graph, its time.
struct Arc {
    int to;
    int edge;
    double time;
};

class LegTimes {
public:
    /// Up to this many reachable nodes the table is dense (kDense² doubles: 72 MB), from
    /// kDenseAlways on only while the full searches that fill it (rows x arcs) stay within
    /// kDenseSearchWork: a survey line of 2 000 waypoints took longer to tabulate than to plan.
    static constexpr std::size_t kDense = 3000;
    static constexpr std::size_t kDenseAlways = 1000;
    static constexpr double kDenseSearchWork = 2e7;
    /// What time() answers for a leg that needs a search of its own.
    static constexpr double kUnknown = -1.0;

    /// out: the arcs of every node; reachable: the nodes a route can use, position: each node's
    /// index in it (-1 when not reachable). Paths use reachable nodes only (no route passes
    /// through any other).
    LegTimes(const std::vector<std::vector<Arc>>& out, const std::vector<int>& reachable, const std::vector<int>& position,
             std::size_t near);

    /// The leg's time: 0 for a == b, inf when there is no path. Without a dense table, kUnknown
    /// when b is neither near a nor joined to it by an edge (the caller searches).
    double time(int a, int b) const {
        if (by_node_) return dense_[static_cast<std::size_t>(a) * position_.size() + static_cast<std::size_t>(b)];
        if (a == b) return 0.0;
        const int pa = position_[static_cast<std::size_t>(a)], pb = position_[static_cast<std::size_t>(b)];
        if (pa < 0 || pb < 0) return kUnknown;
        if (!dense_.empty()) return dense_[static_cast<std::size_t>(pa) * r_ + static_cast<std::size_t>(pb)];
        return sparse_time(a, b);
    }
    /// Appends the leg's nodes after a (b last) and their edges when b is near a or joined to it
    /// by an edge; false otherwise (the caller searches).
    bool path(int a, int b, std::vector<int>& nodes, std::vector<int>& edges) const;
    /// The reachable nodes nearest to v by time (v excluded), nearest first.
    const std::vector<int>& near(int v) const { return near_[static_cast<std::size_t>(position_[static_cast<std::size_t>(v)])]; }
    /// Whether every leg is one read (see kDense).
    bool dense() const { return !dense_.empty(); }
    /// The table by node (leg a -> b at a * n + b, n the graph's nodes), or null: the local
    /// search's innermost loops read it directly.
    const double* by_node() const { return by_node_ ? dense_.data() : nullptr; }

private:
    struct Settled {
        int node;
        int previous;  ///< the node before on the fastest path from the table's source (-1 at it)
        int edge;
        double time;
    };
    bool dense_fits(const std::vector<std::vector<Settled>>& tables) const;
    double sparse_time(int a, int b) const;
    const Settled* settled(int a, int b) const;
    const Arc* direct(int a, int b) const;

    std::vector<int> position_;
    std::size_t r_;
    std::vector<std::vector<Arc>> arcs_;       ///< per reachable position: arcs to reachable nodes, by head
    /// The near nodes' paths of every reachable node, by node: those of position i are
    /// settled_[first_[i] .. first_[i + 1]), their nodes in settled_nodes_ alike.
    std::vector<Settled> settled_;
    std::vector<int> settled_nodes_;
    std::vector<std::size_t> first_;
    std::vector<std::vector<int>> near_;
    /// r x r by position, or n x n by node when the graph has at most kDense nodes (by_node_: the
    /// local search reads legs millions of times, and dropping the two position lookups saved
    /// 10-15 % of its time on OPLib up to 400 nodes), or empty. By node, a node that is not
    /// reachable has kUnknown legs but to itself.
    std::vector<double> dense_;
    bool by_node_ = false;
    std::vector<int> single_;                  ///< with dense_: the edge of a one-edge leg, else -1
};

}  // namespace auvplan::detail
