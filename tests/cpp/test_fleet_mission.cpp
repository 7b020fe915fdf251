// Fleet supervision on a hand-built area: the first allocation splits the work, a lost vehicle's
// nodes are taken by another that has the time (and stay unserved without re-allocation), the
// step-by-step interface flies the same mission, and bad input is named.
#include <auvplan/fleet_mission.hpp>
#include <gtest/gtest.h>

#include <algorithm>

using namespace auvplan;

namespace {
// Still water, speed 2 m/s, D = 2 000 m (1 000 s). Vehicle B (index 1) starts and ends at node 0 in
// the middle; vehicle A (index 0) starts at node 1 beside cluster L and ends at node 2. Cluster L
// (nodes 3, 4; score 5 each) is west, M (5, 6) north and R (7, 8) east (score 1 each). A's battery
// (900 s) reaches L only; B's (4 300 s) two clusters (M and R: 3 440 s) but not three (4 830 s).
constexpr double D = 2000.0;
OperatingGraph area() {
    Eigen::MatrixX3d p(9, 3);
    p << 0, 0, 50, -D, -0.3 * D, 50, -D, -0.35 * D, 50, -D, 0, 50, -D, 0.05 * D, 50, 0, D, 50, 0.05 * D, D, 50, D, 0,
        50, D, 0.05 * D, 50;
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < 9; ++i)
        for (int j = i + 1; j < 9; ++j) pairs.push_back({i, j});
    Eigen::MatrixX2i e(static_cast<Eigen::Index>(pairs.size()), 2);
    for (std::size_t k = 0; k < pairs.size(); ++k) e.row(static_cast<Eigen::Index>(k)) << pairs[k].first, pairs[k].second;
    Eigen::VectorXd scores(9);
    scores << 0, 0, 0, 5, 5, 1, 1, 1, 1;
    return OperatingGraph(p, e, scores);
}

std::vector<FleetVehicle> fleet() {
    FleetVehicle a, b;
    a.vehicle = b.vehicle = Vehicle::unconstrained(2.0);
    // The paper's rule: still water is forecast exactly, and the times above leave no margin.
    a.options.policy = b.options.policy = ReroutePolicy::Paper;
    a.battery_time = 900.0;
    a.start = 1;
    a.target = 2;
    b.battery_time = 4300.0;
    b.start = b.target = 0;
    return {a, b};
}

bool collected_by(const FleetReport& r, int node, int vehicle) { return r.collector[static_cast<std::size_t>(node)] == vehicle; }
}  // namespace

TEST(FleetMission, TheFirstAllocationSplitsTheWorkAndEveryVehicleCompletes) {
    const OperatingGraph g = area();
    const UniformCurrentField still(0.0, 0.0);
    FleetSupervisor fleet_supervisor(g, still, fleet());
    const FleetReport r = fleet_supervisor.run(still);
    EXPECT_EQ(r.first_plan.score, 14.0);
    for (int v : {3, 4}) EXPECT_EQ(r.first_plan.owner[static_cast<std::size_t>(v)], 0);
    for (int v : {5, 6, 7, 8}) EXPECT_EQ(r.first_plan.owner[static_cast<std::size_t>(v)], 1);
    for (const MissionReport& m : r.vehicles) EXPECT_EQ(m.status, MissionStatus::Completed) << m.message;
    EXPECT_EQ(r.score, 14.0);
    for (int v : {3, 4}) EXPECT_TRUE(collected_by(r, v, 0));
}

TEST(FleetMission, ALostVehiclesNodesAreTakenByAnotherThatHasTheTime) {
    const OperatingGraph g = area();
    const UniformCurrentField still(0.0, 0.0);
    FleetMissionOptions with, without;
    with.losses = without.losses = {{0, 10.0}};  // A is lost on its first leg
    without.reallocate = false;
    const FleetReport r = FleetSupervisor(g, still, fleet(), with).run(still);
    const FleetReport r0 = FleetSupervisor(g, still, fleet(), without).run(still);
    EXPECT_EQ(r.vehicles[0].status, MissionStatus::Aborted);
    EXPECT_TRUE(r.lost[0]);
    EXPECT_EQ(r.vehicles[1].status, MissionStatus::Completed) << r.vehicles[1].message;
    // B arrives at its first node, learns that L is offered, and gives up a cluster of score 2 for
    // L's 10: it has 3 300 s left and L and home take at most 3 050 s.
    for (int v : {3, 4}) EXPECT_TRUE(collected_by(r, v, 1)) << "node " << v;
    ASSERT_FALSE(r.reallocations.empty());
    const ReallocationRecord& first = r.reallocations.front();
    EXPECT_EQ(first.vehicle, 1);
    EXPECT_NE(std::find(first.taken.begin(), first.taken.end(), 3), first.taken.end());
    EXPECT_GE(first.time, 900.0);  // at its first arrival, not before: it learns at a node
    // Without re-allocation L stays unserved.
    EXPECT_EQ(r0.vehicles[1].status, MissionStatus::Completed);
    for (int v : {3, 4}) EXPECT_EQ(r0.collector[static_cast<std::size_t>(v)], -1);
    EXPECT_GT(r.score, r0.score);
    EXPECT_TRUE(r0.reallocations.empty());
}

TEST(FleetMission, TheStepByStepInterfaceFliesTheSameMission) {
    const OperatingGraph g = area();
    const UniformCurrentField still(0.0, 0.0);
    FleetMissionOptions options;
    options.losses = {{0, 10.0}};
    const FleetReport simulated = FleetSupervisor(g, still, fleet(), options).run(still);
    // Fleet software: vehicle A reports its loss before any leg; B flies and reports its legs.
    FleetSupervisor stepped(g, still, fleet());
    stepped.lose(0, "no contact");
    EXPECT_TRUE(stepped.done(0));
    while (!stepped.done()) {
        const int k = stepped.next_vehicle();
        ASSERT_EQ(k, 1);
        const LocalPath& path = stepped.plan_next_leg(k);
        stepped.report_leg(k, evaluate_path(path.points, still, Vehicle::unconstrained(2.0)).travel_time);
    }
    const FleetReport r = stepped.report();
    EXPECT_EQ(r.vehicles[0].message, "no contact");
    EXPECT_EQ(r.vehicles[1].visited, simulated.vehicles[1].visited);
    EXPECT_EQ(r.score, simulated.score);
    EXPECT_EQ(stepped.next_vehicle(), -1);
}

TEST(FleetMission, BadInputIsNamed) {
    const OperatingGraph g = area();
    const UniformCurrentField still(0.0, 0.0);
    EXPECT_THROW(FleetSupervisor(g, still, {}), std::invalid_argument);
    std::vector<FleetVehicle> v = fleet();
    v[1].battery_time = -1.0;
    try {
        FleetSupervisor(g, still, v);
        FAIL() << "a negative battery was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("vehicles[1].battery_time"), std::string::npos) << e.what();
    }
    FleetMissionOptions o;
    o.losses = {{5, 1.0}};
    EXPECT_THROW(FleetSupervisor(g, still, fleet(), o), std::invalid_argument);
    FleetSupervisor f(g, still, fleet());
    EXPECT_THROW(f.report_leg(7, 1.0), std::invalid_argument);
}
