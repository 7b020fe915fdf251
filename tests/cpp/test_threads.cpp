// Graphs, fields and obstacles are immutable after construction and shared across threads:
// eight threads planning routes, legs and whole missions on one set of them get exactly the
// answers of one thread. `make tsan` runs this under ThreadSanitizer, which fails the test on any
// data race.
#include <auvplan/local_planner.hpp>
#include <auvplan/mission.hpp>
#include <auvplan/obstacles.hpp>
#include <auvplan/route_planner.hpp>
#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

using namespace auvplan;

namespace {
struct Shared {
    OperatingGraph graph = [] {
        RandomGraphOptions o;
        o.n_nodes = 20;
        o.seed = 7;
        return OperatingGraph::random(o);
    }();
    std::shared_ptr<const LambVortexField> vortices = std::make_shared<LambVortexField>([] {
        LambVortexOptions o;
        o.n_vortices = 3;
        o.seed = 4;
        o.peak_speed_ratio = 0.5;
        return LambVortexField::random(o);
    }());
    std::shared_ptr<const ObstructedField> field = [this] {
        Eigen::MatrixX2d square(4, 2);
        square << 4000, 4000, 6000, 4000, 6000, 6000, 4000, 6000;
        auto obstacles = std::make_shared<Obstacles>(std::vector<NoGoZone>{NoGoZone{{square}, -INFINITY, INFINITY, "box"}});
        return std::make_shared<ObstructedField>(vortices, obstacles);
    }();
    Vehicle vehicle = Vehicle::paper();
};

struct Answers {
    std::vector<int> route;
    double leg_time = 0.0;
    Eigen::MatrixX3d leg;
    std::vector<int> visited;
    double remaining = 0.0;
};

MissionOptions quick(std::uint64_t seed) {
    MissionOptions o;
    o.path.settings.foa.iterations = 6;
    o.path.polish_evaluations = 30;
    o.path.problem.samples = 60;
    o.path.settings.set_seed(seed);
    o.route.settings.set_seed(seed);
    return o;
}

Answers work(const Shared& s, std::uint64_t seed) {
    Answers a;
    RouteRequest r;
    r.start = 0;
    r.target = 19;
    r.budget = 7200.0;
    r.edge_times = expected_edge_times(s.graph, s.vehicle, CostModel::Physical, s.field.get());
    a.route = plan_route(s.graph, r, quick(seed).route).nodes;
    const LocalPath leg = plan_local_path({3000, 3500, 10}, {7000, 6500, 30}, *s.field, s.vehicle, quick(seed).path);
    a.leg_time = leg.travel_time;
    a.leg = leg.points;
    MissionSupervisor supervisor(s.graph, *s.vortices, s.vehicle, 7200.0, 0, 19, quick(seed));
    const MissionReport m = supervisor.run(*s.vortices);
    a.visited = m.visited;
    a.remaining = m.remaining_time;
    return a;
}
}  // namespace

TEST(Threads, EightThreadsSharingGraphFieldAndObstaclesGetTheAnswersOfOne) {
    const Shared s;
    constexpr int kThreads = 8;
    std::vector<Answers> alone, together(kThreads);
    for (int k = 0; k < kThreads; ++k) alone.push_back(work(s, static_cast<std::uint64_t>(k)));
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k)
        threads.emplace_back([&, k] { together[static_cast<std::size_t>(k)] = work(s, static_cast<std::uint64_t>(k)); });
    for (auto& t : threads) t.join();
    for (int k = 0; k < kThreads; ++k) {
        const Answers &a = alone[static_cast<std::size_t>(k)], &b = together[static_cast<std::size_t>(k)];
        EXPECT_EQ(a.route, b.route) << k;
        EXPECT_EQ(a.leg_time, b.leg_time) << k;
        EXPECT_TRUE(a.leg == b.leg) << k;
        EXPECT_EQ(a.visited, b.visited) << k;
        EXPECT_EQ(a.remaining, b.remaining) << k;
    }
    EXPECT_GT(alone[0].visited.size(), 3u);
}

TEST(Threads, ARoutePlannedByFourWorkersIsTheRouteOfOne) {
    // The route planner's own workers (threads = 4) run its chains on one shared leg table; the
    // route is the one of a single worker, and ThreadSanitizer sees no race between them.
    RandomGraphOptions go;
    go.n_nodes = 130;
    go.k_nearest = 12;
    go.seed = 3;
    const OperatingGraph g = OperatingGraph::random(go);
    RouteRequest r;
    r.start = 0;
    r.target = 0;
    r.budget = 40000.0;
    r.edge_times = expected_edge_times(g, Vehicle::paper(), CostModel::Paper);
    RoutePlannerOptions one;
    one.kicks = 200;
    one.restarts = 7;
    RoutePlannerOptions four = one;
    four.threads = 4;
    const Route a = plan_route(g, r, one), b = plan_route(g, r, four);
    ASSERT_EQ(a.status, RouteStatus::Feasible);
    EXPECT_EQ(check_route(g, r, b.nodes), "");
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_GT(a.nodes.size(), 5u);
}
