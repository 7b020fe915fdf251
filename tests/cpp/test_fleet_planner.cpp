// The fleet planner: validity on random fleets (vehicles of their own speeds, starts, targets and
// batteries), the exact optimum by brute force on small graphs, determinism, a vehicle that cannot
// start, collected nodes, the time limit and bad input.
#include <auvplan/fleet_planner.hpp>
#include <auvplan/kinematics.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <set>

using namespace auvplan;

namespace {
RouteRequest vehicle_request(const OperatingGraph& g, int start, int target, double budget, double speed) {
    RouteRequest r;
    r.start = start;
    r.target = target;
    r.budget = budget;
    r.edge_times = expected_edge_times(g, Vehicle::unconstrained(speed), CostModel::Paper);
    return r;
}

double shortest(const OperatingGraph& g, const RouteRequest& r) {
    return g.shortest_times(r.start, g.edge_time_table(r.edge_times))[static_cast<std::size_t>(r.target)];
}

std::vector<std::vector<int>> routes_of(const FleetPlan& plan) {
    std::vector<std::vector<int>> routes;
    for (const Route& r : plan.routes) routes.push_back(r.nodes);
    return routes;
}

/// Valid routes, each within its own battery, every node credited at most once and the
/// credits adding up to the fleet's score of the routes.
void expect_valid(const OperatingGraph& g, const FleetRequest& request, const FleetPlan& plan) {
    ASSERT_EQ(plan.routes.size(), request.vehicles.size());
    EXPECT_EQ(check_fleet(g, request, routes_of(plan)), "");
    double credited = 0.0;
    for (std::size_t k = 0; k < plan.routes.size(); ++k) {
        const Route& route = plan.routes[k];
        if (route.status != RouteStatus::Feasible) continue;
        EXPECT_LE(route.time, request.vehicles[k].budget * (1 + 1e-9));
        credited += route.score;
        double own = 0.0;
        for (std::size_t v = 0; v < plan.owner.size(); ++v)
            if (plan.owner[v] == static_cast<int>(k)) {
                EXPECT_NE(std::find(route.nodes.begin(), route.nodes.end(), static_cast<int>(v)), route.nodes.end())
                    << "node " << v << " is credited to vehicle " << k << ", whose route does not visit it";
                own += g.scores()(static_cast<Eigen::Index>(v));
            }
        EXPECT_NEAR(route.score, own, 1e-9);
    }
    EXPECT_NEAR(credited, plan.score, 1e-9);
    EXPECT_NEAR(plan.score, fleet_score(g, request, routes_of(plan)), 1e-9);
}

/// The node sets of every edge-simple walk start -> target within the budget (bit v: node v).
std::set<std::uint32_t> walk_sets(const OperatingGraph& g, const RouteRequest& r) {
    std::vector<char> used(static_cast<std::size_t>(g.n_edges()), 0);
    std::set<std::uint32_t> sets;
    std::function<void(int, double, std::uint32_t)> walk = [&](int u, double time, std::uint32_t visited) {
        if (u == r.target) sets.insert(visited);
        for (int v : g.neighbors(u)) {
            const int e = g.edge_index(u, v);
            if (used[static_cast<std::size_t>(e)]) continue;
            const double t = r.edge_times(e, g.edges()(e, 0) == u ? 0 : 1);
            if (time + t > r.budget * (1 + 1e-12)) continue;
            used[static_cast<std::size_t>(e)] = 1;
            walk(v, time + t, visited | (1u << v));
            used[static_cast<std::size_t>(e)] = 0;
        }
    };
    walk(r.start, 0.0, 1u << r.start);
    return sets;
}
}  // namespace

TEST(FleetPlanner, EveryFleetIsValidOnRandomGraphs) {
    for (std::uint64_t seed = 0; seed < 16; ++seed) {
        RandomGraphOptions go;
        go.n_nodes = 12 + static_cast<int>(seed % 4) * 15;
        go.k_nearest = 3 + static_cast<int>(seed % 2);
        go.seed = seed;
        const OperatingGraph g = OperatingGraph::random(go);
        const int n = go.n_nodes;
        FleetRequest request;
        const int vehicles = 1 + static_cast<int>(seed % 4);
        for (int k = 0; k < vehicles; ++k) {
            const int start = (k * 5) % n, target = (n - 1 - k * 3) % n;
            const double speed = 1.0 + 0.5 * k;  // each vehicle its own edge times
            RouteRequest r = vehicle_request(g, start, target, 0.0, speed);
            r.budget = shortest(g, r) * (1.5 + k) + (start == target ? 3000.0 : 0.0);
            request.vehicles.push_back(r);
        }
        for (RouteObjective objective : {RouteObjective::Score, RouteObjective::ScoreFill}) {
            FleetPlannerOptions o;
            o.seed = seed;
            o.objective = objective;
            o.kicks = 2000;
            SCOPED_TRACE("seed " + std::to_string(seed) + " " + to_string(objective));
            const FleetPlan plan = plan_fleet(g, request, o);
            for (const Route& route : plan.routes) ASSERT_EQ(route.status, RouteStatus::Feasible) << route.message;
            expect_valid(g, request, plan);
            EXPECT_FALSE(plan.progress.empty());
        }
    }
}

TEST(FleetPlanner, ExactOptimumOnSmallGraphs) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        RandomGraphOptions go;
        go.n_nodes = 9;
        go.k_nearest = 3;
        go.seed = 300 + seed;
        Eigen::VectorXd scores(9);
        for (int i = 0; i < 9; ++i) scores(i) = 1 + (i * 5 + static_cast<int>(seed)) % 7;
        const OperatingGraph base = OperatingGraph::random(go);
        const OperatingGraph g(base.positions(), base.edges(), scores);
        // Two vehicles from different starts to different targets, one 1.6 times as fast.
        RouteRequest a = vehicle_request(g, 0, 4, 0.0, 1.0), b = vehicle_request(g, 8, 2, 0.0, 1.6);
        for (double factor : {1.3, 2.0, 3.0}) {
            a.budget = shortest(g, a) * factor;
            b.budget = shortest(g, b) * factor;
            FleetRequest request;
            request.vehicles = {a, b};
            double best = 0.0;
            for (std::uint32_t sa : walk_sets(g, a))
                for (std::uint32_t sb : walk_sets(g, b)) {
                    double s = 0.0;
                    for (int v = 0; v < 9; ++v)
                        if ((sa | sb) >> v & 1u) s += scores(v);
                    best = std::max(best, s);
                }
            FleetPlannerOptions o;
            o.seed = seed;
            const FleetPlan plan = plan_fleet(g, request, o);
            SCOPED_TRACE("seed " + std::to_string(seed) + " factor " + std::to_string(factor));
            expect_valid(g, request, plan);
            EXPECT_NEAR(plan.score, best, 1e-9);
        }
    }
}

TEST(FleetPlanner, NodesAreSharedOutNotCountedTwice) {
    // Two vehicles on the same start and target of a star: each leaf is worth taking, and the
    // battery of one vehicle reaches only some of them; together they take more than one alone.
    RandomGraphOptions go;
    go.n_nodes = 30;
    go.k_nearest = 4;
    go.seed = 9;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r = vehicle_request(g, 0, 29, 0.0, 1.0);
    r.budget = shortest(g, r) * 2.0;
    FleetRequest one, two;
    one.vehicles = {r};
    two.vehicles = {r, r};
    const FleetPlan p1 = plan_fleet(g, one), p2 = plan_fleet(g, two);
    expect_valid(g, two, p2);
    EXPECT_GT(p2.score, p1.score);
    EXPECT_GT(p2.routes[0].score, 0.0);
    EXPECT_GT(p2.routes[1].score, 0.0);
}

TEST(FleetPlanner, DeterministicForASeed) {
    RandomGraphOptions go;
    go.n_nodes = 80;
    go.k_nearest = 4;
    go.seed = 4;
    const OperatingGraph g = OperatingGraph::random(go);
    FleetRequest request;
    for (int k = 0; k < 3; ++k) {
        RouteRequest r = vehicle_request(g, k, 79 - k, 0.0, 1.0 + 0.2 * k);
        r.budget = shortest(g, r) * 3.0;
        request.vehicles.push_back(r);
    }
    FleetPlannerOptions o;
    o.seed = 11;
    const FleetPlan a = plan_fleet(g, request, o), b = plan_fleet(g, request, o);
    EXPECT_EQ(routes_of(a), routes_of(b));
    EXPECT_EQ(a.owner, b.owner);
    EXPECT_EQ(a.score, b.score);
}

TEST(FleetPlanner, AVehicleThatCannotStartStaysWhereItIs) {
    RandomGraphOptions go;
    go.n_nodes = 20;
    go.seed = 2;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest ok = vehicle_request(g, 0, 19, 0.0, 1.0), short_battery = vehicle_request(g, 3, 15, 0.0, 1.0);
    ok.budget = shortest(g, ok) * 2.0;
    short_battery.budget = shortest(g, short_battery) * 0.5;
    FleetRequest request;
    request.vehicles = {short_battery, ok};
    const FleetPlan plan = plan_fleet(g, request);
    EXPECT_EQ(plan.routes[0].status, RouteStatus::Infeasible);
    EXPECT_TRUE(plan.routes[0].nodes.empty());
    EXPECT_NE(plan.routes[0].message.find("more than the budget"), std::string::npos) << plan.routes[0].message;
    EXPECT_EQ(plan.routes[1].status, RouteStatus::Feasible);
    expect_valid(g, request, plan);
}

TEST(FleetPlanner, CollectedNodesCountForNoVehicle) {
    RandomGraphOptions go;
    go.n_nodes = 25;
    go.seed = 5;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r = vehicle_request(g, 0, 24, 0.0, 1.0);
    r.budget = shortest(g, r) * 4.0;
    FleetRequest request;
    request.vehicles = {r, r};
    request.collected = {3, 7, 11};
    const FleetPlan plan = plan_fleet(g, request);
    expect_valid(g, request, plan);
    for (int c : request.collected) EXPECT_EQ(plan.owner[static_cast<std::size_t>(c)], -1);
}

TEST(FleetPlanner, TimeLimitBoundsTheCall) {
    // 600 nodes and 6 vehicles with an effort no 0.5 s can finish: the call returns near the
    // limit (a generous bound: this is not a timing test) with valid routes.
    RandomGraphOptions go;
    go.n_nodes = 600;
    go.k_nearest = 5;
    go.seed = 6;
    const OperatingGraph g = OperatingGraph::random(go);
    FleetRequest request;
    for (int k = 0; k < 6; ++k) {
        RouteRequest r = vehicle_request(g, k, 599 - k, 0.0, 1.0);
        r.budget = shortest(g, r) * 6.0;
        request.vehicles.push_back(r);
    }
    FleetPlannerOptions o;
    o.kicks = 10000000;
    o.restarts = 100;
    o.patience = 1000000;
    o.time_limit = 0.5;
    const auto t0 = std::chrono::steady_clock::now();
    const FleetPlan plan = plan_fleet(g, request, o);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(wall, 5.0);
    EXPECT_EQ(plan.routes[0].solver_status, Status::TimeLimit);
    expect_valid(g, request, plan);
    EXPECT_GT(plan.score, 0.0);
    // A limit that runs out before the search begins still gives every vehicle a valid route.
    o.time_limit = 1e-9;
    const FleetPlan rushed = plan_fleet(g, request, o);
    for (const Route& route : rushed.routes) EXPECT_EQ(route.status, RouteStatus::Feasible);
    expect_valid(g, request, rushed);
}

TEST(FleetPlanner, BadInputIsNamed) {
    RandomGraphOptions go;
    go.n_nodes = 10;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r = vehicle_request(g, 0, 9, 100.0, 1.0);
    FleetRequest request;
    EXPECT_THROW(plan_fleet(g, request), std::invalid_argument);  // no vehicle
    RouteRequest bad = r;
    bad.budget = -1.0;
    request.vehicles = {r, bad};
    try {
        plan_fleet(g, request);
        FAIL() << "a negative budget was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("vehicles[1].budget"), std::string::npos) << e.what();
    }
    request.vehicles = {r};
    FleetPlannerOptions o;
    o.objective = RouteObjective::TimeFit;
    EXPECT_THROW(plan_fleet(g, request, o), std::invalid_argument);
    o = {};
    o.kicks = -2;  // -1 is the default (by the graph)
    try {
        plan_fleet(g, request, o);
        FAIL() << "kicks = -2 was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("kicks"), std::string::npos) << e.what();
    }
    o = {};
    o.restarts = -2;
    EXPECT_THROW(plan_fleet(g, request, o), std::invalid_argument);
    o = {};
    o.time_limit = 0.0;
    EXPECT_THROW(plan_fleet(g, request, o), std::invalid_argument);
    request.collected = {10};
    EXPECT_THROW(plan_fleet(g, request), std::invalid_argument);
}
