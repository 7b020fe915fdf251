#include <auvplan/graph.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace auvplan;

namespace {
OperatingGraph square() {
    Eigen::MatrixX3d p(4, 3);
    p << 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0;
    Eigen::MatrixX2i e(4, 2);
    e << 0, 1, 1, 2, 2, 3, 3, 0;
    return OperatingGraph(p, e);
}
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(Graph, BasicsAndDefaults) {
    const OperatingGraph g = square();
    EXPECT_EQ(g.n_nodes(), 4);
    EXPECT_EQ(g.n_edges(), 4);
    EXPECT_EQ(g.scores(), Eigen::VectorXd::Ones(4));
    EXPECT_EQ(g.neighbors(0), (std::vector<int>{1, 3}));
    EXPECT_TRUE(g.has_edge(3, 2));
    EXPECT_FALSE(g.has_edge(0, 2));
    EXPECT_DOUBLE_EQ(g.edge_lengths()(1), 10.0);
    EXPECT_TRUE(g.is_connected());
}

TEST(Graph, ValidationNamesTheProblem) {
    Eigen::MatrixX3d p = Eigen::MatrixX3d::Zero(3, 3);
    Eigen::MatrixX2i e(2, 2);
    e << 0, 1, 1, 0;
    EXPECT_NE(error_of([&] { OperatingGraph(p, e); }).find("duplicate"), std::string::npos);
    e << 0, 1, 2, 2;
    EXPECT_NE(error_of([&] { OperatingGraph(p, e); }).find("self loop"), std::string::npos);
    e << 0, 1, 1, 3;
    EXPECT_NE(error_of([&] { OperatingGraph(p, e); }).find("edges[1]"), std::string::npos);
    e << 0, 1, 1, 2;
    p(1, 2) = std::nan("");
    EXPECT_NE(error_of([&] { OperatingGraph(p, e); }).find("positions[1]"), std::string::npos);
    p(1, 2) = 0;
    EXPECT_NE(error_of([&] { OperatingGraph(p, e, Eigen::Vector2d(1, 1)); }).find("scores"), std::string::npos);
    EXPECT_NE(error_of([&] { OperatingGraph(p, e, Eigen::Vector3d(1, -1, 1)); }).find("scores[1]"), std::string::npos);
}

TEST(Graph, ShortestTimesDirectional) {
    const OperatingGraph g = square();
    // Going around clockwise costs 1 s per edge, anticlockwise 5 s.
    Eigen::MatrixX2d t(4, 2);
    t << 1, 5, 1, 5, 1, 5, 1, 5;
    const auto rule = g.edge_time_table(t);
    const auto times = g.shortest_times(0, rule);
    EXPECT_DOUBLE_EQ(times[1], 1.0);
    EXPECT_DOUBLE_EQ(times[2], 2.0);
    EXPECT_DOUBLE_EQ(times[3], 3.0);  // 0->1->2->3 beats 0->3 (5 s)
    EXPECT_EQ(g.shortest_path(0, 3, rule), (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(g.shortest_times(3, rule)[0], 1.0);
    // An unusable direction (inf) is skipped; unreachable nodes get inf and an empty path.
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::MatrixX3d p(3, 3);
    p << 0, 0, 0, 1, 0, 0, 2, 0, 0;
    Eigen::MatrixX2i e(1, 2);
    e << 0, 1;
    const OperatingGraph apart(p, e);
    Eigen::MatrixX2d one(1, 2);
    one << 2.0, inf;
    const auto r2 = apart.edge_time_table(one);
    EXPECT_EQ(apart.shortest_times(0, r2)[1], 2.0);
    EXPECT_TRUE(std::isinf(apart.shortest_times(1, r2)[0]));
    EXPECT_TRUE(apart.shortest_path(0, 2, r2).empty());
    EXPECT_FALSE(apart.is_connected());
    EXPECT_THROW(apart.shortest_times(5, r2), std::invalid_argument);
}

TEST(Graph, ShortestTimesMatchBruteForceOnRandomGraph) {
    RandomGraphOptions o;
    o.n_nodes = 12;
    o.seed = 5;
    const OperatingGraph g = OperatingGraph::random(o);
    auto rule = [&](int a, int b) { return g.distance(a, b) / 2.0 + (a < b ? 1.0 : 3.0); };
    // Floyd-Warshall as the independent reference.
    const int n = g.n_nodes();
    std::vector<std::vector<double>> d(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
    for (int i = 0; i < n; ++i) {
        d[i][i] = 0;
        for (int j : g.neighbors(i)) d[i][j] = rule(i, j);
    }
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
    for (int s = 0; s < n; ++s) {
        const auto t = g.shortest_times(s, rule);
        for (int j = 0; j < n; ++j) EXPECT_NEAR(t[j], d[s][j], 1e-9);
    }
}

TEST(Graph, RandomIsConnectedSeededAndInExtent) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        RandomGraphOptions o;
        o.seed = seed;
        o.n_nodes = 30;
        o.k_nearest = 1;  // sparse: relies on the component joining
        const OperatingGraph g = OperatingGraph::random(o);
        EXPECT_TRUE(g.is_connected()) << "seed " << seed;
        EXPECT_GE(g.positions().minCoeff(), 0.0);
        EXPECT_LE(g.positions().col(0).maxCoeff(), o.extent_x);
        EXPECT_LE(g.positions().col(2).maxCoeff(), o.extent_z);
    }
    RandomGraphOptions o;
    EXPECT_EQ(OperatingGraph::random(o).edges(), OperatingGraph::random(o).edges());
    o.n_nodes = 1;
    EXPECT_THROW(OperatingGraph::random(o), std::invalid_argument);
}
