#pragma once
// The operating graph (eq. 1-3): waypoints in a 3D volume joined by undirected edges.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace auvplan {

/// Options of OperatingGraph::random.
struct RandomGraphOptions {
    int n_nodes = 40;
    double extent_x = 10000.0;  ///< nodes uniform in [0, extent_x] x [0, extent_y] x [0, extent_z] (m)
    double extent_y = 10000.0;
    double extent_z = 100.0;
    /// Each node is joined to its k nearest neighbours (3D distance). Components left apart are
    /// then joined, nearest pair of nodes first, until the graph is connected.
    int k_nearest = 4;
    std::uint64_t seed = 0;

    void validate() const;
};

/// Time of travelling an edge in a given direction: edge_time(from, to) in seconds.
using EdgeTimeRule = std::function<double(int from, int to)>;

/// Waypoints (n,3), undirected edges (m,2) and node scores (n). Immutable after construction.
class OperatingGraph {
public:
    /// Validates: finite positions, edge indices in [0, n), no self loops, no duplicate edges
    /// (in either orientation), finite non-negative scores. scores empty means all 1.
    OperatingGraph(Eigen::MatrixX3d positions, Eigen::MatrixX2i edges, Eigen::VectorXd scores = {});

    /// A seeded random graph, connected by construction (see RandomGraphOptions).
    static OperatingGraph random(const RandomGraphOptions& options);

    int n_nodes() const { return static_cast<int>(positions_.rows()); }
    int n_edges() const { return static_cast<int>(edges_.rows()); }
    const Eigen::MatrixX3d& positions() const { return positions_; }
    const Eigen::MatrixX2i& edges() const { return edges_; }
    const Eigen::VectorXd& scores() const { return scores_; }
    Eigen::Vector3d position(int node) const;

    /// Neighbours of a node, ascending.
    const std::vector<int>& neighbors(int node) const;
    /// Index of the edge joining a and b (either orientation), or -1.
    int edge_index(int a, int b) const;
    bool has_edge(int a, int b) const { return edge_index(a, b) >= 0; }
    /// 3D Euclidean length l_ij of every edge (m).
    Eigen::VectorXd edge_lengths() const;
    double distance(int a, int b) const;
    bool is_connected() const;

    /// Earliest arrival time at every node from source (Dijkstra) under a directed edge-time
    /// rule; +inf where unreachable. A rule returning inf or NaN marks the direction unusable;
    /// a negative time is an error.
    std::vector<double> shortest_times(int source, const EdgeTimeRule& edge_time) const;
    /// Node sequence of a fastest path source -> target; empty when unreachable.
    std::vector<int> shortest_path(int source, int target, const EdgeTimeRule& edge_time) const;
    /// Edge-time rule from a table (m,2): column 0 is edges(k,0) -> edges(k,1), column 1 back.
    EdgeTimeRule edge_time_table(const Eigen::MatrixX2d& times) const;

private:
    void check_node(const char* name, int node) const;
    void dijkstra(int source, const EdgeTimeRule& edge_time, std::vector<double>& time,
                  std::vector<int>& previous) const;

    Eigen::MatrixX3d positions_;
    Eigen::MatrixX2i edges_;
    Eigen::VectorXd scores_;
    std::vector<std::vector<int>> neighbors_;
    std::vector<std::vector<int>> neighbor_edges_;  // edge index parallel to neighbors_
};

}  // namespace auvplan
