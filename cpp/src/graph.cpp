#include "auvplan/graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string edge_text(const Eigen::MatrixX2i& edges, Eigen::Index k) {
    return "(" + std::to_string(edges(k, 0)) + ", " + std::to_string(edges(k, 1)) + ")";
}

/// Union-find over node indices, for joining components.
struct Components {
    std::vector<int> parent;
    explicit Components(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    }
    bool join(int a, int b) {
        a = find(a);
        b = find(b);
        if (a == b) return false;
        parent[a] = b;
        return true;
    }
};
}  // namespace

void RandomGraphOptions::validate() const {
    constexpr int kMaxNodes = 1000000;  // a bound on memory, checked before anything is built
    if (n_nodes < 2 || n_nodes > kMaxNodes)
        detail::fail_argument("n_nodes", n_nodes, "must lie in [2, " + std::to_string(kMaxNodes) + "]");
    detail::require_positive("extent_x", extent_x);
    detail::require_positive("extent_y", extent_y);
    detail::require_non_negative("extent_z", extent_z);
    if (k_nearest < 1) detail::fail_argument("k_nearest", k_nearest, "must be at least 1");
}

OperatingGraph::OperatingGraph(Eigen::MatrixX3d positions, Eigen::MatrixX2i edges, Eigen::VectorXd scores)
    : positions_(std::move(positions)), edges_(std::move(edges)), scores_(std::move(scores)) {
    const int n = n_nodes();
    if (n < 1) detail::fail_argument("positions.shape[0]", n, "needs at least one node");
    for (int i = 0; i < n; ++i)
        if (!positions_.row(i).allFinite())
            detail::fail_argument("positions[" + std::to_string(i) + "]", "non-finite", "must be finite");
    if (scores_.size() == 0) scores_ = Eigen::VectorXd::Ones(n);
    if (scores_.size() != n)
        detail::fail_argument("scores.size", scores_.size(), "must equal the number of nodes (" + std::to_string(n) + ")");
    for (int i = 0; i < n; ++i)
        if (!(scores_(i) >= 0.0) || !std::isfinite(scores_(i)))
            detail::fail_argument("scores[" + std::to_string(i) + "]", scores_(i), "must be finite and non-negative");

    neighbors_.assign(static_cast<std::size_t>(n), {});
    neighbor_edges_.assign(static_cast<std::size_t>(n), {});
    for (Eigen::Index k = 0; k < edges_.rows(); ++k) {
        const int a = edges_(k, 0), b = edges_(k, 1);
        if (a < 0 || a >= n || b < 0 || b >= n)
            detail::fail_argument("edges[" + std::to_string(k) + "]", edge_text(edges_, k),
                                  "node index out of range [0, " + std::to_string(n) + ")");
        if (a == b) detail::fail_argument("edges[" + std::to_string(k) + "]", edge_text(edges_, k), "self loop");
        const auto dup = std::find(neighbors_[a].begin(), neighbors_[a].end(), b);
        if (dup != neighbors_[a].end())
            detail::fail_argument("edges[" + std::to_string(k) + "]", edge_text(edges_, k),
                                  "duplicate of edges[" +
                                      std::to_string(neighbor_edges_[a][static_cast<std::size_t>(dup - neighbors_[a].begin())]) + "]");
        neighbors_[a].push_back(b);
        neighbor_edges_[a].push_back(static_cast<int>(k));
        neighbors_[b].push_back(a);
        neighbor_edges_[b].push_back(static_cast<int>(k));
    }
    for (int i = 0; i < n; ++i) {  // sort neighbours ascending, keeping edge ids parallel
        std::vector<std::size_t> order(neighbors_[i].size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return neighbors_[i][p] < neighbors_[i][q]; });
        std::vector<int> nb, ne;
        for (auto o : order) {
            nb.push_back(neighbors_[i][o]);
            ne.push_back(neighbor_edges_[i][o]);
        }
        neighbors_[i] = std::move(nb);
        neighbor_edges_[i] = std::move(ne);
    }
}

OperatingGraph OperatingGraph::random(const RandomGraphOptions& options) {
    options.validate();
    const int n = options.n_nodes;
    detail::Rng rng(options.seed);
    Eigen::MatrixX3d pos(n, 3);
    for (int i = 0; i < n; ++i) {
        pos(i, 0) = rng.uniform(0.0, options.extent_x);
        pos(i, 1) = rng.uniform(0.0, options.extent_y);
        pos(i, 2) = rng.uniform(0.0, options.extent_z);
    }
    auto dist = [&](int a, int b) { return (pos.row(a) - pos.row(b)).norm(); };
    std::vector<std::pair<int, int>> pairs;
    auto add = [&](int a, int b) {
        const auto e = std::minmax(a, b);
        pairs.emplace_back(e.first, e.second);
    };
    const int k = std::min(options.k_nearest, n - 1);
    for (int i = 0; i < n; ++i) {
        std::vector<int> others;
        for (int j = 0; j < n; ++j)
            if (j != i) others.push_back(j);
        std::partial_sort(others.begin(), others.begin() + k, others.end(),
                          [&](int a, int b) { return dist(i, a) < dist(i, b) || (dist(i, a) == dist(i, b) && a < b); });
        for (int q = 0; q < k; ++q) add(i, others[q]);
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    // Join the components left apart, shortest bridge first (Kruskal on the complete graph).
    Components comp(n);
    for (auto [a, b] : pairs) comp.join(a, b);
    std::vector<std::pair<double, std::pair<int, int>>> candidates;
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
            if (comp.find(a) != comp.find(b)) candidates.push_back({dist(a, b), {a, b}});
    std::sort(candidates.begin(), candidates.end());
    for (const auto& c : candidates)
        if (comp.join(c.second.first, c.second.second)) pairs.push_back(c.second);
    Eigen::MatrixX2i edges(static_cast<Eigen::Index>(pairs.size()), 2);
    for (std::size_t e = 0; e < pairs.size(); ++e) {
        edges(static_cast<Eigen::Index>(e), 0) = pairs[e].first;
        edges(static_cast<Eigen::Index>(e), 1) = pairs[e].second;
    }
    return OperatingGraph(pos, edges);
}

void OperatingGraph::check_node(const char* name, int node) const {
    if (node < 0 || node >= n_nodes())
        detail::fail_argument(name, node, "node index out of range [0, " + std::to_string(n_nodes()) + ")");
}

Eigen::Vector3d OperatingGraph::position(int node) const {
    check_node("node", node);
    return positions_.row(node).transpose();
}

const std::vector<int>& OperatingGraph::neighbors(int node) const {
    check_node("node", node);
    return neighbors_[node];
}

int OperatingGraph::edge_index(int a, int b) const {
    check_node("a", a);
    check_node("b", b);
    const auto& nb = neighbors_[a];
    const auto it = std::lower_bound(nb.begin(), nb.end(), b);
    if (it == nb.end() || *it != b) return -1;
    return neighbor_edges_[a][static_cast<std::size_t>(it - nb.begin())];
}

Eigen::VectorXd OperatingGraph::edge_lengths() const {
    Eigen::VectorXd l(edges_.rows());
    for (Eigen::Index k = 0; k < edges_.rows(); ++k) l(k) = distance(edges_(k, 0), edges_(k, 1));
    return l;
}

double OperatingGraph::distance(int a, int b) const {
    check_node("a", a);
    check_node("b", b);
    return (positions_.row(a) - positions_.row(b)).norm();
}

bool OperatingGraph::is_connected() const {
    Components comp(n_nodes());
    for (Eigen::Index k = 0; k < edges_.rows(); ++k) comp.join(edges_(k, 0), edges_(k, 1));
    for (int i = 1; i < n_nodes(); ++i)
        if (comp.find(i) != comp.find(0)) return false;
    return true;
}

void OperatingGraph::dijkstra(int source, const EdgeTimeRule& edge_time, std::vector<double>& time,
                              std::vector<int>& previous) const {
    check_node("source", source);
    if (!edge_time) throw std::invalid_argument("edge_time: an edge-time rule is required");
    const auto n = static_cast<std::size_t>(n_nodes());
    time.assign(n, kInf);
    previous.assign(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    time[source] = 0.0;
    queue.push({0.0, source});
    while (!queue.empty()) {
        const auto [t, a] = queue.top();
        queue.pop();
        if (t > time[a]) continue;
        for (int b : neighbors_[a]) {
            const double dt = edge_time(a, b);
            if (dt < 0.0)
                detail::fail_argument("edge_time(" + std::to_string(a) + ", " + std::to_string(b) + ")", dt,
                                      "must be non-negative");
            if (!std::isfinite(dt)) continue;
            if (t + dt < time[b]) {
                time[b] = t + dt;
                previous[b] = a;
                queue.push({time[b], b});
            }
        }
    }
}

std::vector<double> OperatingGraph::shortest_times(int source, const EdgeTimeRule& edge_time) const {
    std::vector<double> time;
    std::vector<int> previous;
    dijkstra(source, edge_time, time, previous);
    return time;
}

std::vector<int> OperatingGraph::shortest_path(int source, int target, const EdgeTimeRule& edge_time) const {
    check_node("target", target);
    std::vector<double> time;
    std::vector<int> previous;
    dijkstra(source, edge_time, time, previous);
    if (!std::isfinite(time[target])) return {};
    std::vector<int> path;
    for (int v = target; v != -1; v = previous[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

EdgeTimeRule OperatingGraph::edge_time_table(const Eigen::MatrixX2d& times) const {
    if (times.rows() != edges_.rows())
        detail::fail_argument("edge_times.shape[0]", times.rows(),
                              "must equal the number of edges (" + std::to_string(edges_.rows()) + ")");
    for (Eigen::Index k = 0; k < times.rows(); ++k)
        for (int c = 0; c < 2; ++c)
            if (std::isnan(times(k, c)) || times(k, c) < 0.0)
                detail::fail_argument("edge_times[" + std::to_string(k) + "][" + std::to_string(c) + "]", times(k, c),
                                      "must be non-negative (inf marks an unusable direction)");
    // The rule owns a copy of the graph so that it stays valid on its own.
    return [graph = *this, times](int from, int to) {
        const int k = graph.edge_index(from, to);
        if (k < 0) return std::numeric_limits<double>::infinity();
        return graph.edges_(k, 0) == from ? times(k, 0) : times(k, 1);
    };
}

}  // namespace auvplan
