// The route planner: validity on many random graphs, exact optima by brute force, the paper's
// time_fit cost by hand, determinism, re-planning entry points, round trips and bad input.
#include <auvplan/kinematics.hpp>
#include <auvplan/reference_planner.hpp>
#include <auvplan/route_planner.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <set>

using namespace auvplan;

namespace {
RouteRequest request_for(const OperatingGraph& g, int start, int target, double budget) {
    RouteRequest r;
    r.start = start;
    r.target = target;
    r.budget = budget;
    r.edge_times = expected_edge_times(g, Vehicle::unconstrained(1.0), CostModel::Paper);
    return r;
}

RoutePlannerOptions seeded(std::uint64_t seed, const std::string& solver = "foa+ls") {
    RoutePlannerOptions o;
    o.solver = solver;
    o.settings.set_seed(seed);
    return o;
}

/// Every edge-simple walk start -> target within the budget: the best score and, at that score,
/// the least and the most time.
struct Optimum {
    double score, least_time, most_time;
};
Optimum brute_force(const OperatingGraph& g, const RouteRequest& r) {
    std::vector<char> used(static_cast<std::size_t>(g.n_edges()), 0);
    for (int e : r.removed_edges) used[static_cast<std::size_t>(e)] = 1;
    std::vector<int> count(static_cast<std::size_t>(g.n_nodes()), 0);
    std::vector<char> collected(static_cast<std::size_t>(g.n_nodes()), 0);
    for (int c : r.collected) collected[static_cast<std::size_t>(c)] = 1;
    Optimum best{-1.0, 0.0, 0.0};
    std::function<void(int, double, double)> walk = [&](int u, double time, double score) {
        if (u == r.target) {
            if (score > best.score + 1e-9) {
                best = {score, time, time};
            } else if (std::abs(score - best.score) <= 1e-9) {
                best.least_time = std::min(best.least_time, time);
                best.most_time = std::max(best.most_time, time);
            }
        }
        for (int v : g.neighbors(u)) {
            const int e = g.edge_index(u, v);
            if (used[static_cast<std::size_t>(e)]) continue;
            const double t = r.edge_times(e, g.edges()(e, 0) == u ? 0 : 1);
            if (time + t > r.budget * (1 + 1e-12)) continue;
            used[static_cast<std::size_t>(e)] = 1;
            const bool fresh = count[static_cast<std::size_t>(v)]++ == 0 && !collected[static_cast<std::size_t>(v)];
            walk(v, time + t, score + (fresh ? g.scores()(v) : 0.0));
            --count[static_cast<std::size_t>(v)];
            used[static_cast<std::size_t>(e)] = 0;
        }
    };
    ++count[static_cast<std::size_t>(r.start)];
    walk(r.start, 0.0, collected[static_cast<std::size_t>(r.start)] ? 0.0 : g.scores()(r.start));
    return best;
}

void expect_valid(const OperatingGraph& g, const RouteRequest& r, const Route& route) {
    ASSERT_EQ(route.status, RouteStatus::Feasible) << route.message;
    EXPECT_EQ(check_route(g, r, route.nodes), "");
    ASSERT_EQ(route.expected_leg_times.size() + 1, route.nodes.size());
    double sum = 0.0;
    for (double t : route.expected_leg_times) sum += t;
    EXPECT_NEAR(route.time, sum, 1e-9 * std::max(1.0, sum));
    EXPECT_LE(route.time, r.budget * (1 + 1e-9));
    std::set<int> distinct(route.nodes.begin(), route.nodes.end());
    double score = 0.0;
    for (int v : distinct)
        if (std::find(r.collected.begin(), r.collected.end(), v) == r.collected.end()) score += g.scores()(v);
    EXPECT_NEAR(route.score, score, 1e-9);
}
}  // namespace

TEST(RoutePlanner, EveryRouteIsValidOnRandomGraphs) {
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
        RandomGraphOptions go;
        go.n_nodes = 10 + static_cast<int>(seed % 5) * 8;
        go.k_nearest = 2 + static_cast<int>(seed % 3);
        go.seed = seed;
        const OperatingGraph g = OperatingGraph::random(go);
        const int target = static_cast<int>(seed * 7 % static_cast<std::uint64_t>(go.n_nodes));
        RouteRequest r = request_for(g, 0, target, 0.0);
        const double shortest = g.shortest_times(0, g.edge_time_table(r.edge_times))[static_cast<std::size_t>(target)];
        for (double factor : {0.5, 1.0, 1.5, 3.0, 8.0}) {
            r.budget = shortest * factor + (target == 0 ? 2000.0 * factor : 0.0);
            for (const char* solver : {"foa+ls", "foa", "nlopt:GN_CRS2_LM"}) {
                RoutePlannerOptions o = seeded(seed, solver);
                o.objective = static_cast<RouteObjective>(seed % 3);  // score, score_fill, time_fit in turn
                const Route route = plan_route(g, r, o);
                SCOPED_TRACE(std::string(solver) + " seed " + std::to_string(seed) + " factor " + std::to_string(factor));
                if (r.budget < shortest * (1 - 1e-12)) {
                    EXPECT_EQ(route.status, RouteStatus::Infeasible);
                    EXPECT_TRUE(route.nodes.empty());
                    EXPECT_FALSE(route.message.empty());
                } else {
                    expect_valid(g, r, route);
                }
            }
        }
    }
}

TEST(RoutePlanner, ExactOptimumOnSmallGraphs) {
    int longest = 0, cases = 0;  // score_fill routes as long as the longest optimum
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
        RandomGraphOptions go;
        go.n_nodes = 8;
        go.k_nearest = 3;
        go.seed = 100 + seed;
        Eigen::VectorXd scores(8);
        for (int i = 0; i < 8; ++i) scores(i) = 1 + (i * 7 + static_cast<int>(seed)) % 5;
        const OperatingGraph base = OperatingGraph::random(go);
        const OperatingGraph g(base.positions(), base.edges(), scores);
        RouteRequest r = request_for(g, 0, 5, 0.0);
        const double shortest = g.shortest_times(0, g.edge_time_table(r.edge_times))[5];
        for (double factor : {1.2, 2.0, 3.5}) {
            r.budget = shortest * factor;
            const Optimum best = brute_force(g, r);
            const Route route = plan_route(g, r, seeded(seed));
            expect_valid(g, r, route);
            EXPECT_NEAR(route.score, best.score, 1e-9) << "seed " << seed << " factor " << factor;
            EXPECT_LE(route.time, best.least_time * (1 + 1e-9) + 1e-9) << "ties go to the shorter time";
            RoutePlannerOptions fill = seeded(seed);
            fill.objective = RouteObjective::ScoreFill;
            const Route filled = plan_route(g, r, fill);
            expect_valid(g, r, filled);
            EXPECT_NEAR(filled.score, best.score, 1e-9) << "seed " << seed << " factor " << factor;
            // The fill is a heuristic (the longest walk is a longest-path problem): never shorter than
            // the shortest optimum, close to the longest, and the longest on most graphs.
            EXPECT_GE(filled.time, best.least_time * (1 - 1e-9) - 1e-9) << "seed " << seed << " factor " << factor;
            EXPECT_GE(filled.time, 0.85 * best.most_time) << "seed " << seed << " factor " << factor;
            longest += filled.time >= best.most_time * (1 - 1e-9);
            ++cases;
        }
    }
    EXPECT_GE(longest, cases * 8 / 10) << longest << " of " << cases;
}

TEST(RoutePlanner, ScoreFillTakesAScorelessLoop) {
    // 0 - 1 - 2 in a line, and a triangle 1 - 3 - 4 - 1 of nodes worth nothing. With budget for the
    // loop, score takes the straight route and score_fill the loop too, in either direction.
    Eigen::MatrixX3d p(5, 3);
    p << 0, 0, 0, 10, 0, 0, 20, 0, 0, 7, 4, 0, 13, 4, 0;
    Eigen::MatrixX2i e(5, 2);
    e << 0, 1, 1, 2, 1, 3, 3, 4, 4, 1;
    Eigen::VectorXd scores(5);
    scores << 1, 1, 1, 0, 0;
    const OperatingGraph g(p, e, scores);
    RouteRequest r = request_for(g, 0, 2, 40.0);
    const Route plain = plan_route(g, r, seeded(1));
    EXPECT_EQ(plain.nodes, (std::vector<int>{0, 1, 2}));
    RoutePlannerOptions fill = seeded(1);
    fill.objective = RouteObjective::ScoreFill;
    const Route filled = plan_route(g, r, fill);
    expect_valid(g, r, filled);
    EXPECT_EQ(filled.nodes.size(), 6u);
    EXPECT_NEAR(filled.time, 20.0 + 5.0 + 6.0 + 5.0, 1e-9);  // the line and the loop 1-3-4-1 (5 + 6 + 5)
    EXPECT_EQ(filled.score, 3.0);
    r.budget = 35.0;  // the loop no longer fits
    EXPECT_EQ(plan_route(g, r, fill).nodes, (std::vector<int>{0, 1, 2}));
}

TEST(RoutePlanner, TimeFitCostByHand) {
    // A square 0-1-2-3-0 with a diagonal 0-2; unit-speed times are the lengths.
    Eigen::MatrixX3d p(4, 3);
    p << 0, 0, 0, 3, 0, 0, 3, 4, 0, 0, 4, 0;
    Eigen::MatrixX2i e(5, 2);
    e << 0, 1, 1, 2, 2, 3, 3, 0, 0, 2;
    const OperatingGraph g(p, e);
    RouteRequest r = request_for(g, 0, 2, 12.0);
    // The paper's eq. 8 as written: |T_R - T_τ| · max(0, T_R / T_τ).
    EXPECT_DOUBLE_EQ(route_time_fit_cost(7.0, 12.0), 5.0 * 7.0 / 12.0);
    EXPECT_DOUBLE_EQ(route_time_fit_cost(12.0, 12.0), 0.0);
    EXPECT_DOUBLE_EQ(route_time_fit_cost(15.0, 12.0), 3.0 * 15.0 / 12.0);
    RoutePlannerOptions o;
    o.objective = RouteObjective::TimeFit;
    const Route route = plan_route(g, r, o);
    expect_valid(g, r, route);
    // Within 12 s the routes to 2 are 0-2 (5 s) and 0-1-2 / 0-3-2 (7 s); every longer walk needs
    // 0-1-2-3-0-2 (19 s). The closest fit from below is 7 s: cost 5 · 7/12.
    EXPECT_NEAR(route.time, 7.0, 1e-12);
    EXPECT_NEAR(route.cost, 5.0 * 7.0 / 12.0, 1e-12);
    r.budget = 19.0;
    const Route full = plan_route(g, r, o);
    expect_valid(g, r, full);
    EXPECT_NEAR(full.time, 19.0, 1e-12);  // 0-1-2-3-0-2 fills the battery exactly
    EXPECT_NEAR(full.cost, 0.0, 1e-12);
}

TEST(RoutePlanner, SameSeedSameRoute) {
    RandomGraphOptions go;
    go.n_nodes = 60;
    go.seed = 3;
    const OperatingGraph g = OperatingGraph::random(go);
    const RouteRequest r = request_for(g, 0, 30, 30000.0);
    for (const char* solver : {"foa+ls", "foa", "nlopt:GN_ISRES"}) {
        const Route a = plan_route(g, r, seeded(4, solver)), b = plan_route(g, r, seeded(4, solver));
        EXPECT_EQ(a.nodes, b.nodes) << solver;
        EXPECT_EQ(a.log.best, b.log.best) << solver;
    }
}

TEST(RoutePlanner, ReplanningFromAnyNodeWithRemovedEdgesAndCollectedNodes) {
    RandomGraphOptions go;
    go.n_nodes = 40;
    go.seed = 8;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r = request_for(g, 0, 39, 40000.0);
    const Route first = plan_route(g, r);
    expect_valid(g, r, first);
    ASSERT_GE(first.nodes.size(), 4u);
    // Fly two legs, then re-plan from there with what is left.
    RouteRequest again = r;
    again.start = first.nodes[2];
    again.budget = r.budget - first.expected_leg_times[0] - first.expected_leg_times[1];
    again.removed_edges = {g.edge_index(first.nodes[0], first.nodes[1]), g.edge_index(first.nodes[1], first.nodes[2])};
    again.collected = {first.nodes[0], first.nodes[1], first.nodes[2]};
    const Route rest = plan_route(g, again);
    expect_valid(g, again, rest);
    for (int e : again.removed_edges)
        for (std::size_t k = 0; k + 1 < rest.nodes.size(); ++k) EXPECT_NE(g.edge_index(rest.nodes[k], rest.nodes[k + 1]), e);
    EXPECT_NEAR(rest.score + 3.0, first.score, first.score);  // the collected three are not counted again
    const auto [score, time] = std::pair<double, double>{rest.score, rest.time};
    EXPECT_GE(score, 0.0);
    EXPECT_LE(time, again.budget);
}

TEST(RoutePlanner, RoundTripIsPlannedLikeAnyRoute) {
    RandomGraphOptions go;
    go.n_nodes = 30;
    go.seed = 2;
    const OperatingGraph g = OperatingGraph::random(go);
    const RouteRequest r = request_for(g, 5, 5, 25000.0);
    const Route route = plan_route(g, r);
    expect_valid(g, r, route);
    EXPECT_GT(route.nodes.size(), 3u);
    EXPECT_EQ(route.nodes.front(), 5);
    EXPECT_EQ(route.nodes.back(), 5);
}

TEST(RoutePlanner, CutOffTargetIsInfeasibleNotACrash) {
    // Two components: 0-1 and 2-3.
    Eigen::MatrixX3d p(4, 3);
    p << 0, 0, 0, 1, 0, 0, 5, 0, 0, 6, 0, 0;
    Eigen::MatrixX2i e(2, 2);
    e << 0, 1, 2, 3;
    const OperatingGraph g(p, e);
    const RouteRequest r = request_for(g, 0, 3, 100.0);
    const Route route = plan_route(g, r);
    EXPECT_EQ(route.status, RouteStatus::Infeasible);
    EXPECT_TRUE(route.nodes.empty());
    EXPECT_NE(route.message.find("cannot be reached"), std::string::npos) << route.message;
    // A one-way current: an edge that cannot be flown in one direction is an inf time.
    RouteRequest one_way = request_for(g, 1, 0, 100.0);
    one_way.edge_times(0, 1) = std::numeric_limits<double>::infinity();
    EXPECT_EQ(plan_route(g, one_way).status, RouteStatus::Infeasible);
}

TEST(RoutePlanner, RejectsBadInput) {
    RandomGraphOptions go;
    go.n_nodes = 10;
    const OperatingGraph g = OperatingGraph::random(go);
    auto bad = [&](auto edit, const std::string& name) {
        RouteRequest r = request_for(g, 0, 9, 1e5);
        edit(r);
        try {
            plan_route(g, r);
            ADD_FAILURE() << "no error for " << name;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    };
    bad([](RouteRequest& r) { r.start = 10; }, "start");
    bad([](RouteRequest& r) { r.target = -1; }, "target");
    bad([](RouteRequest& r) { r.budget = -1.0; }, "budget");
    bad([](RouteRequest& r) { r.budget = NAN; }, "budget");
    bad([](RouteRequest& r) { r.edge_times.conservativeResize(3, 2); }, "edge_times");
    bad([](RouteRequest& r) { r.edge_times(0, 0) = -2.0; }, "edge_times[0][0]");
    bad([](RouteRequest& r) { r.removed_edges = {999}; }, "removed_edges");
    bad([](RouteRequest& r) { r.collected = {-3}; }, "collected");
    RoutePlannerOptions o;
    o.solver = "tabu";
    EXPECT_THROW(RoutePlanner{o}, std::invalid_argument);
    EXPECT_THROW(route_objective_from_string("fastest"), std::invalid_argument);
    EXPECT_THROW(expected_edge_times(g, Vehicle::paper(), CostModel::Physical), std::invalid_argument);  // no field
}

TEST(RoutePlanner, PhysicalEdgeTimesDependOnDirection) {
    RandomGraphOptions go;
    go.n_nodes = 12;
    const OperatingGraph g = OperatingGraph::random(go);
    const UniformCurrentField field(1.0, 0.0);
    const Eigen::MatrixX2d t = expected_edge_times(g, Vehicle::paper(), CostModel::Physical, &field);
    const Eigen::MatrixX2d still = expected_edge_times(g, Vehicle::paper(), CostModel::Paper);
    int differ = 0;
    for (int k = 0; k < g.n_edges(); ++k) {
        const Eigen::Vector3d d = g.position(g.edges()(k, 1)) - g.position(g.edges()(k, 0));
        if (std::abs(d.x()) > 1.0) {
            EXPECT_EQ(d.x() > 0, t(k, 0) < t(k, 1));  // downstream is faster
            ++differ;
        }
        EXPECT_NEAR(still(k, 0), d.norm() / Vehicle::paper().speed, 1e-9);
    }
    EXPECT_GT(differ, 0);
}

TEST(RoutePlanner, AnEdgeSteeperThanThePitchLimitTakesItsDepthChange) {
    // 100 m across and 70 m down (35 degrees) under a 20 degree pitch limit: the vehicle descends at
    // most V sin 20 degrees, so in still water the edge takes 70 / (V sin 20) however it is flown
    // (the straight 122 m would take a third less). A gentle edge keeps its straight time.
    Eigen::MatrixX3d nodes(3, 3);
    nodes << 0.0, 0.0, 0.0, 100.0, 0.0, 70.0, 2100.0, 0.0, 80.0;
    Eigen::MatrixX2i edges(2, 2);
    edges << 0, 1, 1, 2;
    const OperatingGraph g(nodes, edges);
    const Vehicle v = Vehicle::paper();
    const UniformCurrentField still(0.0, 0.0);
    const Eigen::MatrixX2d t = expected_edge_times(g, v, CostModel::Physical, &still);
    const double climb = 70.0 / (v.speed * std::sin(v.pitch_max));
    EXPECT_NEAR(t(0, 0), climb, 1e-9);
    EXPECT_NEAR(t(0, 1), climb, 1e-9);
    EXPECT_GT(climb, 1.4 * std::hypot(100.0, 70.0) / v.speed);
    EXPECT_NEAR(t(1, 0), std::hypot(2000.0, 10.0) / v.speed, 1e-6);
    // Without a pitch limit the straight line serves.
    const Eigen::MatrixX2d free = expected_edge_times(g, Vehicle::unconstrained(v.speed), CostModel::Physical, &still);
    EXPECT_NEAR(free(0, 0), std::hypot(100.0, 70.0) / v.speed, 1e-6);
}

TEST(RoutePlanner, AnEdgeAcrossACurrentBarrierTakesTheWayRound) {
    // Three strong vortices (peak 1.2-2 times the vehicle speed) across the straight line: the
    // straight leg cannot be flown, the way round can, and the edge gets its time (not inf);
    // dropped_edges then has nothing to say about it.
    Eigen::MatrixX2d centers(3, 2);
    centers << 3596.1, 345.0, 4659.5, -709.6, 6035.1, 368.6;
    const LambVortexField field(centers, Eigen::Vector3d(572.7, 703.3, 955.0), Eigen::Vector3d(19695.8, 36403.2, -40764.6));
    Eigen::MatrixX3d nodes(2, 3);
    nodes << 0.0, 0.0, 10.0, 8272.5, 0.0, 10.0;
    Eigen::MatrixX2i edges(1, 2);
    edges << 0, 1;
    const OperatingGraph g(nodes, edges);
    const Vehicle v = Vehicle::paper();
    ASSERT_FALSE(std::isfinite(straight_leg_time(nodes.row(0).transpose(), nodes.row(1).transpose(), field, v.speed, 0.0, 83)));
    const Eigen::MatrixX2d t = expected_edge_times(g, v, CostModel::Physical, &field);
    ReferencePlannerOptions fine;
    fine.grid_cells = 256;
    fine.stencil_radius = 4;
    const double forth = plan_reference_path(nodes.row(0).transpose(), nodes.row(1).transpose(), field, v.speed, fine).travel_time;
    ASSERT_TRUE(std::isfinite(forth));
    EXPECT_GE(t(0, 0), 0.97 * forth);
    EXPECT_LE(t(0, 0), 1.10 * forth);
    EXPECT_TRUE(std::isfinite(t(0, 1)));
    EXPECT_TRUE(dropped_edges(g, t, v, &field).empty());
}

namespace {
/// A complete graph on the given points (Euclidean times at speed 1), as the OPLib instances are.
OperatingGraph complete_graph(const Eigen::MatrixX2d& xy, const Eigen::VectorXd& scores) {
    const int n = static_cast<int>(xy.rows());
    Eigen::MatrixX3d pos = Eigen::MatrixX3d::Zero(n, 3);
    pos.leftCols(2) = xy;
    Eigen::MatrixX2i edges(n * (n - 1) / 2, 2);
    int k = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) edges.row(k++) << i, j;
    return OperatingGraph(pos, edges, scores);
}

/// OPLib's second-generation scores: 1 + (7141 i + 73) mod 100.
Eigen::VectorXd oplib_gen2_scores(int n) {
    Eigen::VectorXd scores(n);
    for (int i = 0; i < n; ++i) scores(i) = 1.0 + (7141 * i + 73) % 100;
    return scores;
}

Eigen::MatrixX2d uniform_points(int n, double side, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Eigen::MatrixX2d xy(n, 2);
    for (int i = 0; i < n; ++i) xy.row(i) << side * (rng() >> 11) * 0x1.0p-53, side * (rng() >> 11) * 0x1.0p-53;
    return xy;
}

/// n uniform points in 1 km x 1 km as a complete graph with OPLib's second-generation scores.
OperatingGraph gen2_instance(int n, std::uint64_t seed) {
    return complete_graph(uniform_points(n, 1000.0, seed), oplib_gen2_scores(n));
}
}  // namespace

TEST(RoutePlanner, ARemoteClusterOfHighScoresIsFound) {
    // OPLib's third generation in miniature: 60 nodes of score 1 round the depot, 60 of score 10
    // in a cluster 1 000 m away; the budget reaches the far cluster with 500 m to tour it. Any
    // route that stays home scores at most 61; the far cluster holds 600.
    Eigen::MatrixX2d xy(121, 2);
    Eigen::VectorXd scores(121);
    xy.row(0) << 0.0, 0.0;
    scores(0) = 0.0;
    const Eigen::MatrixX2d home = uniform_points(60, 200.0, 1), far = uniform_points(60, 200.0, 2);
    for (int i = 0; i < 60; ++i) {
        xy.row(1 + i) = home.row(i) - Eigen::RowVector2d(100.0, 100.0);
        scores(1 + i) = 1.0;
        xy.row(61 + i) = far.row(i) + Eigen::RowVector2d(1000.0, -100.0);
        scores(61 + i) = 10.0;
    }
    const OperatingGraph g = complete_graph(xy, scores);
    const RouteRequest r = request_for(g, 0, 0, 2600.0);
    const Route route = plan_route(g, r, seeded(0));
    expect_valid(g, r, route);
    EXPECT_GT(route.score, 300.0);
}

TEST(RoutePlanner, EveryScoreStructureGivesValidRoutesOnLargeGraphs) {
    // Unit, random, growing with the distance from the depot, and clustered scores on 160 nodes
    // (the neighbour-list search), a round trip and a start != target each.
    const int n = 160;
    const Eigen::MatrixX2d xy = uniform_points(n, 1000.0, 7);
    std::mt19937_64 rng(3);
    for (int structure = 0; structure < 4; ++structure) {
        Eigen::VectorXd scores(n);
        for (int i = 0; i < n; ++i) {
            const double d = (xy.row(i) - xy.row(0)).norm();
            scores(i) = structure == 0 ? 1.0 : structure == 1 ? 1.0 + static_cast<double>(rng() % 100)
                        : structure == 2 ? 1.0 + std::floor(99.0 * d / 1400.0) : (xy(i, 0) > 700.0 ? 50.0 : 1.0);
        }
        const OperatingGraph g = complete_graph(xy, scores);
        for (const auto& [start, target] : {std::pair{0, 0}, std::pair{0, n - 1}}) {
            const RouteRequest r = request_for(g, start, target, 2000.0);
            expect_valid(g, r, plan_route(g, r, seeded(1)));
        }
    }
}

TEST(RoutePlanner, SparseGraphsBeyondTheDenseTableGiveValidRoutes) {
    // Nodes joined to their 4 nearest: 3 500 are more than the dense leg table holds, and 2 500
    // would need a full search per row to fill it; either way legs come from the near tables,
    // the edges and searches of their own.
    for (int n : {2500, 3500}) {
        RandomGraphOptions go;
        go.n_nodes = n;
        go.extent_x = go.extent_y = 90000.0 * std::sqrt(n / 3500.0);
        go.seed = 5;
        const OperatingGraph g = OperatingGraph::random(go);
        RouteRequest r = request_for(g, 0, 1, 1.0);
        r.budget = 3.0 * (g.shortest_times(0, g.edge_time_table(r.edge_times))[1] + 20000.0);
        const Route route = plan_route(g, r, seeded(2));
        expect_valid(g, r, route);
        EXPECT_GT(route.nodes.size(), 20u) << n << " nodes";
    }
}

TEST(RoutePlanner, ALargeGraphPlansAsItsReachablePartAlone) {
    // 3 500 nodes are more than the leg table indexed by node holds: the nodes a round trip can
    // reach are tabulated by their positions among the reachable ones instead. The graph of
    // those nodes alone (the same order, so the same positions) is tabulated by node; the search
    // sees the same legs either way, so it plans the same route.
    RandomGraphOptions go;
    go.n_nodes = 3500;
    go.extent_x = go.extent_y = 90000.0;
    go.seed = 8;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r = request_for(g, 0, 0, 1.0);
    const std::vector<double> from = g.shortest_times(0, g.edge_time_table(r.edge_times));
    for (std::size_t reach : {60u, 300u}) {  // every node everywhere, and near lists
        std::vector<double> sorted = from;
        std::sort(sorted.begin(), sorted.end());
        r.budget = 2.0 * sorted[reach];  // symmetric times: out and back to the reach-th nearest
        std::vector<int> index(from.size(), -1), nodes;
        for (std::size_t v = 0; v < from.size(); ++v)
            if (2.0 * from[v] <= r.budget) index[v] = static_cast<int>(nodes.size()), nodes.push_back(static_cast<int>(v));
        Eigen::MatrixX3d positions(static_cast<Eigen::Index>(nodes.size()), 3);
        Eigen::VectorXd scores(static_cast<Eigen::Index>(nodes.size()));
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            positions.row(static_cast<Eigen::Index>(k)) = g.positions().row(nodes[k]);
            scores(static_cast<Eigen::Index>(k)) = g.scores()(nodes[k]);
        }
        std::vector<std::pair<int, int>> kept;
        for (int e = 0; e < g.n_edges(); ++e) {
            const int a = index[static_cast<std::size_t>(g.edges()(e, 0))], b = index[static_cast<std::size_t>(g.edges()(e, 1))];
            if (a >= 0 && b >= 0) kept.push_back({a, b});
        }
        Eigen::MatrixX2i edges(static_cast<Eigen::Index>(kept.size()), 2);
        for (std::size_t k = 0; k < kept.size(); ++k) edges.row(static_cast<Eigen::Index>(k)) << kept[k].first, kept[k].second;
        const OperatingGraph part(positions, edges, scores);
        RouteRequest rp = request_for(part, 0, 0, r.budget);

        const Route route = plan_route(g, r, seeded(3)), alone = plan_route(part, rp, seeded(3));
        expect_valid(g, r, route);
        expect_valid(part, rp, alone);
        std::vector<int> mapped;
        for (int v : alone.nodes) mapped.push_back(nodes[static_cast<std::size_t>(v)]);
        EXPECT_EQ(route.nodes, mapped) << nodes.size() << " reachable nodes";
        EXPECT_GT(route.nodes.size(), 10u) << nodes.size() << " reachable nodes";  // not a trivial route
    }
}

TEST(RoutePlanner, ThreadsDoNotChangeTheResult) {
    const OperatingGraph g = gen2_instance(250, 11);
    const RouteRequest r = request_for(g, 0, 0, 3000.0);
    RoutePlannerOptions one = seeded(4), two = seeded(4);
    two.threads = 2;
    const Route a = plan_route(g, r, one), b = plan_route(g, r, one), c = plan_route(g, r, two);
    expect_valid(g, r, a);
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.nodes, c.nodes);
    EXPECT_EQ(a.time, c.time);
}

TEST(RoutePlanner, TheTimeLimitBoundsTheWholeCallAndKeepsTheBest) {
    // 1 200 nodes, an effort no machine finishes in seconds (10^8 kicks, 1 000 chains) and a limit
    // of 1.5 s: the call returns near the limit with a valid route no worse than any it reported.
    // The bound is loose (set-up under sanitizers is slow): the call must not run on for minutes.
    const OperatingGraph g = gen2_instance(1200, 13);
    const RouteRequest r = request_for(g, 0, 0, 6000.0);
    RoutePlannerOptions o = seeded(0);
    o.kicks = 100000000;
    o.restarts = 1000;
    o.settings.foa.time_limit = 1e-3;
    const Route quick = plan_route(g, r, o);  // set-up and one construction: the floor
    expect_valid(g, r, quick);
    o.settings.foa.time_limit = 1.5;
    const Route route = plan_route(g, r, o);
    expect_valid(g, r, route);
    EXPECT_LE(route.wall_time, 1.5 + 3.0 * quick.wall_time + 1.0);
    ASSERT_FALSE(route.progress.empty());
    for (std::size_t k = 1; k < route.progress.size(); ++k) {
        EXPECT_GE(route.progress[k].score, route.progress[k - 1].score);
        EXPECT_GE(route.progress[k].seconds, route.progress[k - 1].seconds);
    }
    EXPECT_EQ(route.progress.back().score, route.score);
    EXPECT_GE(route.score, quick.score);
}
