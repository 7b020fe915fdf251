// The mission supervisor: whole simulated missions, the step-by-step interface, re-routing
// policies and their invariants.
#include <auvplan/error.hpp>
#include <auvplan/mission.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace auvplan;

namespace {
struct Scenario {
    OperatingGraph graph = OperatingGraph::random(RandomGraphOptions{});
    LambVortexField field = [] {
        LambVortexOptions o;
        o.seed = 4;
        o.peak_speed_ratio = 0.5;
        return LambVortexField::random(o);
    }();
    Vehicle vehicle = Vehicle::paper();
};

MissionOptions quick() {
    MissionOptions o;
    o.policy = ReroutePolicy::Paper;  // the paper's rule (the robust policy's tests set theirs)
    o.path.settings.foa.iterations = 15;  // fast legs: these tests are about the supervisor
    o.path.polish_evaluations = 100;
    return o;
}

double expected_rest(const Scenario& s, const std::vector<int>& route, const MissionOptions& o) {
    const Eigen::MatrixX2d t = expected_edge_times(s.graph, s.vehicle, o.edge_cost_model, &s.field);
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < route.size(); ++k) {
        const int e = s.graph.edge_index(route[k], route[k + 1]);
        sum += t(e, s.graph.edges()(e, 0) == route[k] ? 0 : 1);
    }
    return sum;
}

void expect_consistent(const MissionReport& r, int start) {
    ASSERT_FALSE(r.visited.empty());
    EXPECT_EQ(r.visited.front(), start);
    ASSERT_EQ(r.visited.size(), r.legs.size() + 1);
    double flown = 0.0;
    for (std::size_t k = 0; k < r.legs.size(); ++k) {
        EXPECT_EQ(r.legs[k].from, r.visited[k]);
        EXPECT_EQ(r.legs[k].to, r.visited[k + 1]);
        EXPECT_NEAR(r.legs[k].start_time, flown, 1e-9 * std::max(1.0, flown));
        flown += r.legs[k].actual_time;
    }
    EXPECT_NEAR(r.route_time, flown, 1e-9 * std::max(1.0, flown));
    EXPECT_NEAR(r.remaining_time, r.battery_time - r.route_time, 1e-9 * r.battery_time);
    EXPECT_NEAR(r.compute_time, r.route_compute_time + r.path_compute_time, 1e-12);
}
}  // namespace

TEST(Mission, PaperMissionCompletesWithinTheBattery) {
    const Scenario s;
    MissionSupervisor supervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, quick());
    const MissionReport r = supervisor.run(s.field);
    EXPECT_EQ(r.status, MissionStatus::Completed) << r.message;
    expect_consistent(r, 0);
    EXPECT_EQ(r.visited.back(), 39);
    EXPECT_GE(r.remaining_time, 0.0);
    EXPECT_LE(r.route_time, 7200.0);
    EXPECT_EQ(r.first_route.front(), 0);
    EXPECT_GT(r.legs.size(), 3u);
    // Paper policy: a re-route follows exactly the legs that overran (by more than the tolerance).
    std::size_t overruns = 0;
    for (const LegRecord& leg : r.legs)
        if (leg.actual_time > leg.expected_time + quick().reroute_tolerance && leg.to != 39) ++overruns;
    EXPECT_EQ(r.reroutes.size(), overruns);
    EXPECT_NEAR(r.mission_cost, route_time_fit_cost(r.route_time, 7200.0) + r.compute_time, 1e-9);
}

TEST(Mission, LegsFlownOnPathsThatBreakTheLimitsAreReported) {
    // A chain of steep short legs (60 m across, 45 m down: 37 degrees under a 20 degree pitch
    // limit) beside gentle ones. Whatever the local planner manages, the report says exactly how
    // many legs were flown on paths that break the limits.
    Eigen::MatrixX3d nodes(5, 3);
    nodes << 0.0, 0.0, 5.0, 60.0, 0.0, 50.0, 120.0, 0.0, 5.0, 1120.0, 0.0, 20.0, 2120.0, 0.0, 5.0;
    Eigen::MatrixX2i edges(4, 2);
    edges << 0, 1, 1, 2, 2, 3, 3, 4;
    const OperatingGraph g(nodes, edges);
    const UniformCurrentField still(0.0, 0.0);
    MissionSupervisor supervisor(g, still, Vehicle::paper(), 7200.0, 0, 4, quick());
    const MissionReport r = supervisor.run(still);
    ASSERT_EQ(r.status, MissionStatus::Completed) << r.message;
    int broken = 0;
    for (const LegRecord& leg : r.legs) broken += leg.path_status == LocalPathStatus::LimitsViolated;
    int warned = 0;
    for (const std::string& w : r.warnings)
        if (w.find("break the vehicle's limits") != std::string::npos) {
            ++warned;
            EXPECT_EQ(w.rfind(std::to_string(broken) + " of " + std::to_string(r.legs.size()) + " legs", 0), 0u) << w;
        }
    EXPECT_EQ(warned, broken > 0 ? 1 : 0);
    // The steep legs' expected times are their depth change at the pitch limit, not the straight line.
    const double climb = 45.0 / (Vehicle::paper().speed * std::sin(Vehicle::paper().pitch_max));
    EXPECT_NEAR(r.legs[0].expected_time, climb, 1e-9);
}

TEST(Mission, ARerouteNeedsAnOverrunBeyondTheTolerance) {
    // 0.00001 s over a leg's expected time changes no plan; 5 s over does re-plan; a report
    // between legs says the mission is in progress.
    const Scenario s;
    for (double over : {1e-5, 5.0}) {
        MissionSupervisor m(s.graph, s.field, s.vehicle, 7200.0, 0, 39, quick());
        EXPECT_EQ(m.report().status, MissionStatus::InProgress);
        m.plan_next_leg();
        const int from = m.current_node(), to = m.planned_route()[1];
        m.report_leg(expected_edge_times(s.graph, s.vehicle, CostModel::Physical, &s.field)(s.graph.edge_index(from, to),
                                                                                            s.graph.edges()(s.graph.edge_index(from, to), 0) == from ? 0 : 1) + over);
        EXPECT_EQ(m.report().reroutes.size(), over > 1.0 ? 1u : 0u) << over;
        EXPECT_EQ(m.report().status, MissionStatus::InProgress);
    }
    MissionOptions bad = quick();
    bad.reroute_tolerance = -1.0;
    EXPECT_THROW(MissionSupervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, bad), std::invalid_argument);
}

TEST(Mission, StepByStepWithMeasuredTimes) {
    const Scenario s;
    const MissionOptions o = quick();
    MissionSupervisor supervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, o);
    ASSERT_FALSE(supervisor.done());
    const std::vector<int> first = supervisor.planned_route();
    const LocalPath& leg = supervisor.plan_next_leg();
    EXPECT_EQ(leg.points.row(0).transpose(), s.graph.position(first[0]));
    // The vehicle reports a leg 30 % slower than expected: re-route from where it is.
    const double expected = expected_rest(s, {first[0], first[1]}, o);
    supervisor.report_leg(1.3 * expected);
    const MissionReport r = supervisor.report();
    ASSERT_EQ(r.reroutes.size(), 1u);
    EXPECT_EQ(r.reroutes[0].at_node, first[1]);
    EXPECT_NEAR(r.reroutes[0].remaining_time, 7200.0 - 1.3 * expected, 1e-6);
    EXPECT_NE(r.reroutes[0].reason.find("took"), std::string::npos);
    EXPECT_EQ(supervisor.current_node(), first[1]);
    const std::vector<int>& now = supervisor.planned_route();
    EXPECT_EQ(now.front(), first[1]);
    EXPECT_EQ(now.back(), 39);
    EXPECT_LE(expected_rest(s, now, o), r.reroutes[0].remaining_time * (1 + 1e-9));  // never over the battery
    // The flown edge is not used again.
    const int flown = s.graph.edge_index(first[0], first[1]);
    for (std::size_t k = 0; k + 1 < now.size(); ++k) EXPECT_NE(s.graph.edge_index(now[k], now[k + 1]), flown);
    // Fly the rest as planned.
    while (!supervisor.done()) {
        const LocalPath& p = supervisor.plan_next_leg();
        supervisor.report_leg(p.travel_time);
    }
    const MissionReport end = supervisor.report();
    expect_consistent(end, 0);
    EXPECT_EQ(end.status, MissionStatus::Completed) << end.message;
}

TEST(Mission, BatteryAndStartLimits) {
    const Scenario s;
    MissionSupervisor tiny(s.graph, s.field, s.vehicle, 10.0, 0, 39, quick());
    EXPECT_TRUE(tiny.done());
    EXPECT_EQ(tiny.report().status, MissionStatus::InfeasibleStart);
    EXPECT_FALSE(tiny.report().message.empty());
    EXPECT_THROW(tiny.plan_next_leg(), Error);

    MissionSupervisor slow(s.graph, s.field, s.vehicle, 7200.0, 0, 39, quick());
    slow.plan_next_leg();
    slow.report_leg(1e5);  // a leg far longer than the battery
    EXPECT_TRUE(slow.done());
    EXPECT_EQ(slow.report().status, MissionStatus::BatteryExhausted);
    EXPECT_LT(slow.report().remaining_time, 0.0);
}

TEST(Mission, ReservePolicyKeepsTheReserve) {
    const Scenario s;
    MissionOptions o = quick();
    o.policy = ReroutePolicy::Reserve;
    o.reserve = 600.0;
    o.early_gain = 1.0;  // re-plan as soon as any time was gained
    MissionSupervisor supervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, o);
    EXPECT_LE(expected_rest(s, supervisor.planned_route(), o), 7200.0 - 600.0 + 1e-6);
    // Legs 10 % faster than expected: the gain buys a re-plan.
    const std::vector<int> first = supervisor.planned_route();
    supervisor.plan_next_leg();
    supervisor.report_leg(0.9 * expected_rest(s, {first[0], first[1]}, o));
    const MissionReport r = supervisor.report();
    ASSERT_EQ(r.reroutes.size(), 1u);
    EXPECT_NE(r.reroutes[0].reason.find("early"), std::string::npos);
    EXPECT_NEAR(r.reroutes[0].remaining_time, r.remaining_time - 600.0, 1e-6);
    EXPECT_LE(expected_rest(s, supervisor.planned_route(), o), r.reroutes[0].remaining_time * (1 + 1e-9));
    EXPECT_EQ(r.policy, ReroutePolicy::Reserve);
}

TEST(Mission, RejectsMisuse) {
    const Scenario s;
    EXPECT_THROW(MissionSupervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 40, quick()), std::invalid_argument);
    EXPECT_THROW(MissionSupervisor(s.graph, s.field, s.vehicle, -1.0, 0, 39, quick()), std::invalid_argument);
    MissionOptions bad = quick();
    bad.reserve = -5.0;
    EXPECT_THROW(MissionSupervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, bad), std::invalid_argument);
    MissionSupervisor m(s.graph, s.field, s.vehicle, 7200.0, 0, 39, quick());
    EXPECT_THROW(m.report_leg(100.0), Error);  // no leg planned
    m.plan_next_leg();
    EXPECT_THROW(m.report_leg(-1.0), std::invalid_argument);
    EXPECT_THROW(reroute_policy_from_string("lazy"), std::invalid_argument);
    bad = quick();
    bad.forecast_margin = -0.1;
    EXPECT_THROW(MissionSupervisor(s.graph, s.field, s.vehicle, 7200.0, 0, 39, bad), std::invalid_argument);
}

// A hand-built graph in still water at 1 m/s, where every time is a length and every decision
// can be worked out by hand:
//
//            3 (1500, 500)
//           /  \   (a detour of two legs)
//   0 ---- 1 ---- 2        0-1 and 1-2: 1000 s; 1-3 and 3-2: 707.1 s
//
// Start 0, target 2. With 2 414.2 s or more the route is 0-1-3-2 (all four nodes), else 0-1-2.
namespace {
struct Diamond {
    OperatingGraph graph = [] {
        Eigen::MatrixX3d p(4, 3);
        p << 0, 0, 0, 1000, 0, 0, 2000, 0, 0, 1500, 500, 0;
        Eigen::MatrixX2i e(4, 2);
        e << 0, 1, 1, 2, 1, 3, 3, 2;
        return OperatingGraph(p, e);
    }();
    UniformCurrentField still{0.0, 0.0};
    Vehicle vehicle = Vehicle::unconstrained(1.0);
    double detour = 2.0 * std::hypot(500.0, 500.0);  // 1-3-2
};

MissionOptions by_hand(ReroutePolicy policy, double reserve = 0.0) {
    MissionOptions o = quick();
    o.policy = policy;
    o.reserve = reserve;
    o.forecast_margin = 0.0;
    return o;
}

// The robust policy with round priors for hand computation: bias and leg error sd 0.05, 4 sigmas.
MissionOptions robust_by_hand() {
    MissionOptions o = by_hand(ReroutePolicy::Robust);
    o.bias_prior_sd = 0.05;
    o.leg_error_sd = 0.05;
    o.robust_sigmas = 4.0;
    return o;
}
}  // namespace

TEST(MissionByHand, PaperPolicyReroutesOnlyOnAnOverrunAndDropsWhatNoLongerFits) {
    const Diamond d;
    const double battery = 2500.0;  // the detour fits with 85.8 s to spare
    {
        MissionSupervisor m(d.graph, d.still, d.vehicle, battery, 0, 2, by_hand(ReroutePolicy::Paper));
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 3, 2}));
        m.plan_next_leg();
        m.report_leg(1000.0);  // on time: carry on
        EXPECT_TRUE(m.report().reroutes.empty());
        EXPECT_EQ(m.current_node(), 1);
    }
    {
        // 50 s late: a re-route, and the detour (1 414.2 s) still fits the 1 450 s left.
        MissionSupervisor m(d.graph, d.still, d.vehicle, battery, 0, 2, by_hand(ReroutePolicy::Paper));
        m.plan_next_leg();
        m.report_leg(1050.0);
        const MissionReport r = m.report();
        ASSERT_EQ(r.reroutes.size(), 1u);
        EXPECT_EQ(r.reroutes[0].at_node, 1);
        EXPECT_NEAR(r.reroutes[0].remaining_time, 1450.0, 1e-9);
        EXPECT_EQ(r.reroutes[0].old_route, (std::vector<int>{1, 3, 2}));
        EXPECT_EQ(r.reroutes[0].new_route, (std::vector<int>{1, 3, 2}));
    }
    {
        // 100 s late: 1 400 s left, the detour no longer fits: straight on to the target.
        MissionSupervisor m(d.graph, d.still, d.vehicle, battery, 0, 2, by_hand(ReroutePolicy::Paper));
        m.plan_next_leg();
        m.report_leg(1100.0);
        ASSERT_EQ(m.report().reroutes.size(), 1u);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 2}));
        m.plan_next_leg();
        m.report_leg(1000.0);
        const MissionReport r = m.report();
        EXPECT_EQ(r.status, MissionStatus::Completed);
        EXPECT_EQ(r.visited, (std::vector<int>{0, 1, 2}));
        EXPECT_NEAR(r.remaining_time, 400.0, 1e-9);
        EXPECT_EQ(r.score, 3.0);
    }
    {
        // 600 s late: 900 s left, not even 1-2 fits: the battery is declared exhausted.
        MissionSupervisor m(d.graph, d.still, d.vehicle, battery, 0, 2, by_hand(ReroutePolicy::Paper));
        m.plan_next_leg();
        m.report_leg(1600.0);
        EXPECT_TRUE(m.done());
        EXPECT_EQ(m.report().status, MissionStatus::BatteryExhausted);
        EXPECT_NE(m.report().message.find("no route"), std::string::npos);
    }
}

TEST(MissionByHand, SimulatedRunFliesTheWholeDetour) {
    const Diamond d;
    MissionSupervisor m(d.graph, d.still, d.vehicle, 2500.0, 0, 2, by_hand(ReroutePolicy::Paper));
    const MissionReport r = m.run(d.still);  // truth = forecast, still water: every leg on time
    EXPECT_EQ(r.status, MissionStatus::Completed);
    EXPECT_EQ(r.visited, (std::vector<int>{0, 1, 3, 2}));
    EXPECT_TRUE(r.reroutes.empty());
    EXPECT_NEAR(r.route_time, 1000.0 + d.detour, 1e-3);
    expect_consistent(r, 0);
}

TEST(MissionByHand, ReservePolicyDecisions) {
    const Diamond d;
    {
        // Reserve 100 s of 2 600: 2 500 to plan with, the detour fits. 50 s late with 1 550 left:
        // the rest (1 414.2) fits 1 450, no re-route without learning ...
        MissionOptions o = by_hand(ReroutePolicy::Reserve, 100.0);
        o.learn_forecast_error = false;
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2600.0, 0, 2, o);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 3, 2}));
        m.plan_next_leg();
        m.report_leg(1050.0);
        EXPECT_TRUE(m.report().reroutes.empty());
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 3, 2}));
    }
    {
        // ... but learning that the forecast is 5 % optimistic, the rest costs 1 484.9 > 1 450:
        // re-route, and at 5 % slower the detour does not fit: 1-2.
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2600.0, 0, 2, by_hand(ReroutePolicy::Reserve, 100.0));
        const LocalPath& leg = m.plan_next_leg();
        m.report_leg(1.05 * leg.travel_time);
        const MissionReport r = m.report();
        ASSERT_EQ(r.reroutes.size(), 1u);
        EXPECT_NE(r.reroutes[0].reason.find("no longer fits"), std::string::npos);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 2}));
    }
    {
        // Reserve 100 s of 2 450: 2 350 to plan with, only 0-1-2. 100 s early: 1 450 left after
        // the reserve buys the detour (early_gain 50 s).
        MissionOptions o = by_hand(ReroutePolicy::Reserve, 100.0);
        o.early_gain = 50.0;
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2450.0, 0, 2, o);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 2}));
        m.plan_next_leg();
        m.report_leg(900.0);
        const MissionReport r = m.report();
        ASSERT_EQ(r.reroutes.size(), 1u);
        EXPECT_NE(r.reroutes[0].reason.find("early"), std::string::npos);
        EXPECT_NEAR(r.reroutes[0].remaining_time, 1450.0, 1e-9);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 3, 2}));
    }
    {
        // Reserve 300 s of 2 600: only 0-1-2 with the reserve kept. 400 s late, 1 200 left: 1-2
        // (1 000 s) does not fit with the reserve (900 s) but does without: the reserve is spent.
        MissionOptions o = by_hand(ReroutePolicy::Reserve, 300.0);
        o.learn_forecast_error = false;
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2600.0, 0, 2, o);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 2}));
        m.plan_next_leg();
        m.report_leg(1400.0);
        MissionReport r = m.report();
        ASSERT_EQ(r.reroutes.size(), 1u);
        EXPECT_NE(r.reroutes[0].reason.find("reserve is spent"), std::string::npos);
        EXPECT_NEAR(r.reroutes[0].remaining_time, 1200.0, 1e-9);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 2}));
        m.plan_next_leg();
        m.report_leg(1000.0);
        r = m.report();
        EXPECT_EQ(r.status, MissionStatus::Completed);
        EXPECT_EQ(r.reroutes.size(), 1u);  // no further re-plans once the reserve is spent
        EXPECT_NEAR(r.remaining_time, 200.0, 1e-9);
    }
    {
        // At the start the reserve is kept strictly: 0-1-2 needs 2 000 s, the battery less the
        // reserve is 1 900: do not set out.
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2200.0, 0, 2, by_hand(ReroutePolicy::Reserve, 300.0));
        EXPECT_TRUE(m.done());
        EXPECT_EQ(m.report().status, MissionStatus::InfeasibleStart);
        EXPECT_NE(m.report().message.find("reserve"), std::string::npos);
        // The paper policy sets out.
        MissionSupervisor paper(d.graph, d.still, d.vehicle, 2200.0, 0, 2, by_hand(ReroutePolicy::Paper));
        EXPECT_FALSE(paper.done());
        EXPECT_EQ(paper.planned_route(), (std::vector<int>{0, 1, 2}));
    }
    {
        // The forecast margin is a fraction of the time flown: 10 % makes the detour 2 655.6 s,
        // more than 2 600 - 0: 0-1-2.
        MissionOptions o = by_hand(ReroutePolicy::Reserve, 0.0);
        o.forecast_margin = 0.1;
        MissionSupervisor m(d.graph, d.still, d.vehicle, 2600.0, 0, 2, o);
        EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 2}));
    }
}

TEST(MissionByHand, RobustPolicyTakesTheWayHomeWhenALateLegShowsTheForecastOptimistic) {
    // No members: each leg's log error sd 0.05, independent; bias prior sd 0.05; 4 sigmas. In still
    // water at 1 m/s a leg's local path takes its length. At the start routes fill the battery at
    // the forecast (the learnt mean, 0): 0-1-3-2 (2 414.2 s). Its first leg keeps a way home, 0-1
    // then 1-2: sd^2 = 0.0025 (bias) + 2 x 1 000^2 x 0.0025 / 2 000^2 = 0.00375, exp(4 x 0.0612)
    // x 2 000 = 2 555 s of 2 900; so do its later legs flown at the mean (1-3-2 at 1 807 s of 1 900,
    // 3-2 at 938 s of 1 193).
    const Diamond d;
    MissionSupervisor m(d.graph, d.still, d.vehicle, 2900.0, 0, 2, robust_by_hand());
    EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 3, 2}));
    EXPECT_EQ(m.n_forecast_members(), 0);
    m.plan_next_leg();
    m.report_leg(1250.0);  // 25 % late: the bias's posterior mean log(1.25) / 2 = 0.1116, var 0.00125
    // The rest at the mean, exp(0.1116) x 1 414.2 = 1 581 s, still fits the 1 650 left, but after
    // 1-3 the way home 3-2 would not: exp(0.1116 + 4 sqrt(0.00125 + 0.00125)) x 1 414.2 = 1 931 s.
    // Re-planned: 1-3 is ruled out, 1-2 keeps a way home (exp(0.1116 + 4 x 0.0612) x 1 000 = 1 429 s).
    MissionReport r = m.report();
    ASSERT_EQ(r.reroutes.size(), 1u);
    EXPECT_NE(r.reroutes[0].reason.find("way home"), std::string::npos) << r.reroutes[0].reason;
    EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 2}));
    m.plan_next_leg();
    m.report_leg(1250.0);
    r = m.report();
    EXPECT_EQ(r.status, MissionStatus::Completed);
    EXPECT_NEAR(r.remaining_time, 400.0, 1e-9);
    EXPECT_EQ(r.policy, ReroutePolicy::Robust);
    // The paper policy, at the same late legs, keeps the detour (1 414.2 s fits 1 650 at the
    // forecast) and runs out on it.
    MissionSupervisor paper(d.graph, d.still, d.vehicle, 2900.0, 0, 2, by_hand(ReroutePolicy::Paper));
    while (!paper.done()) {
        paper.plan_next_leg();  // in still water at 1 m/s a leg's time is its length
        const auto& route = paper.planned_route();
        const auto here = std::find(route.begin(), route.end(), paper.current_node());
        ASSERT_NE(here + 1, route.end());
        paper.report_leg(1.25 * (d.graph.position(*(here + 1)) - d.graph.position(*here)).norm());
    }
    EXPECT_EQ(paper.report().status, MissionStatus::BatteryExhausted);
}

TEST(MissionByHand, RobustPolicyBuysNodesWhenTheForecastProvesPessimistic) {
    // 2 sigmas, 2 410 s: the detour (2 414.2 s) does not fit at the forecast; 0-1-2 does and
    // keeps its way home (exp(2 x 0.0612) x 2 000 = 2 261 s at the quantile).
    const Diamond d;
    MissionOptions o = robust_by_hand();
    o.robust_sigmas = 2.0;
    MissionSupervisor m(d.graph, d.still, d.vehicle, 2410.0, 0, 2, o);
    EXPECT_EQ(m.planned_route(), (std::vector<int>{0, 1, 2}));
    m.plan_next_leg();
    m.report_leg(800.0);  // 20 % early: posterior mean log(0.8) / 2 = -0.1116
    // 1-2 at the mean takes exp(-0.1116) x 1 000 = 894 s of 1 610: 716 s left where 410 s were
    // planned, re-plan; the detour takes 1 265 s at the mean and keeps its way home (1 398 s at
    // the quantile): bought.
    MissionReport r = m.report();
    ASSERT_EQ(r.reroutes.size(), 1u);
    EXPECT_NE(r.reroutes[0].reason.find("buy more nodes"), std::string::npos) << r.reroutes[0].reason;
    EXPECT_EQ(m.planned_route(), (std::vector<int>{1, 3, 2}));
    m.plan_next_leg();
    m.report_leg(0.8 * 0.5 * d.detour);
    m.plan_next_leg();
    m.report_leg(0.8 * 0.5 * d.detour);
    r = m.report();
    EXPECT_EQ(r.status, MissionStatus::Completed);
    EXPECT_EQ(r.visited, (std::vector<int>{0, 1, 3, 2}));
    EXPECT_NEAR(r.remaining_time, 2410.0 - 800.0 - 0.8 * d.detour, 1e-6);
}

TEST(MissionByHand, RobustPolicyJudgesTheWayHomeByTheForecastMembers) {
    // Defaults (3 sigmas, bias prior sd 0.02; without members each leg's sd 0.06, with members
    // their spread plus 0.01 unresolved), 2 200 s, the only way 0-1-2 (2 000 s). Without members:
    // sd^2 = 0.0004 + 2 x 1 000^2 x 0.0036 / 2 000^2 = 0.0022, exp(3 x 0.0469) x 2 000 = 2 302 s:
    // it does not set out. Members that agree (two still-water copies): sd^2 = 0.0004 + 0.00005,
    // 2 131 s: it does. Members 0.3 m/s east and west of it disagree by a factor of two on every
    // leg: it does not.
    const Diamond d;
    MissionOptions o = by_hand(ReroutePolicy::Robust);
    MissionSupervisor alone(d.graph, d.still, d.vehicle, 2200.0, 0, 2, o);
    EXPECT_EQ(alone.report().status, MissionStatus::InfeasibleStart);
    const UniformCurrentField still{0.0, 0.0}, east{0.3, 0.0}, west{-0.3, 0.0};
    MissionSupervisor agreed(d.graph, d.still, d.vehicle, 2200.0, 0, 2, o, {&still, &still});
    EXPECT_EQ(agreed.n_forecast_members(), 2);
    EXPECT_FALSE(agreed.done());
    EXPECT_EQ(agreed.planned_route(), (std::vector<int>{0, 1, 2}));
    MissionSupervisor split(d.graph, d.still, d.vehicle, 2200.0, 0, 2, o, {&east, &west});
    EXPECT_EQ(split.report().status, MissionStatus::InfeasibleStart);
    EXPECT_THROW(MissionSupervisor(d.graph, d.still, d.vehicle, 2200.0, 0, 2, o, {&still}), std::invalid_argument);
    // Other policies do not read members.
    MissionSupervisor paper(d.graph, d.still, d.vehicle, 2200.0, 0, 2, by_hand(ReroutePolicy::Paper), {&east, &west});
    EXPECT_EQ(paper.n_forecast_members(), 0);
}

TEST(MissionByHand, RobustPolicyWidensAFewMembersSpreadToTheirPredictiveQuantile) {
    // Members in uniform currents of +0.1 and -0.1 m/s along the only way, 0-1-2 (2 000 s in
    // still water): their log ratios -log(1.1) and -log(0.9), mean 0.005; from 4 members sd
    // 0.1159 (n - 1). The normal quantile at 3 sigmas (bias prior 0.02, unresolved 0.01 per leg)
    // would be 2 000 exp(0.005 + 3 x 0.1178) = 2 862 s; the predictive one widens the members' sd
    // 3.44 times (Student's t, 3 degrees of freedom): 2 000 exp(0.005 + 3 x 0.3987) = 6 645 s.
    // With 4 000 s of battery, 4 members do not set out; 64 members of the same spread (sd 0.1011,
    // widened 1.05 times: 2 781 s) do.
    const Diamond d;
    const UniformCurrentField east{0.1, 0.0}, west{-0.1, 0.0};
    std::vector<const CurrentField*> four, many;
    for (int k = 0; k < 4; ++k) four.push_back(k % 2 == 0 ? &east : &west);
    for (int k = 0; k < 64; ++k) many.push_back(k % 2 == 0 ? &east : &west);
    MissionOptions o = by_hand(ReroutePolicy::Robust);
    MissionSupervisor few(d.graph, d.still, d.vehicle, 4000.0, 0, 2, o, four);
    EXPECT_EQ(few.report().status, MissionStatus::InfeasibleStart);
    MissionSupervisor wide(d.graph, d.still, d.vehicle, 6700.0, 0, 2, o, four);
    EXPECT_FALSE(wide.done()) << wide.report().message;
    MissionSupervisor enough(d.graph, d.still, d.vehicle, 4000.0, 0, 2, o, many);
    EXPECT_FALSE(enough.done()) << enough.report().message;
    EXPECT_EQ(enough.n_forecast_members(), 64);
}

TEST(MissionByHand, RobustPolicyRefusesToStartWithoutAWayHome) {
    // With 2 300 s the only way, 0-1-2 (2 000 s), fits at the forecast but not at the quantile
    // (2 555 s): the robust policy does not set out (nothing is lost by not setting out), and
    // says why; the paper policy does.
    const Diamond d;
    MissionSupervisor m(d.graph, d.still, d.vehicle, 2300.0, 0, 2, robust_by_hand());
    EXPECT_TRUE(m.done());
    EXPECT_EQ(m.report().status, MissionStatus::InfeasibleStart);
    EXPECT_NE(m.report().message.find("pessimistic quantile"), std::string::npos) << m.report().message;
    MissionSupervisor paper(d.graph, d.still, d.vehicle, 2300.0, 0, 2, by_hand(ReroutePolicy::Paper));
    EXPECT_FALSE(paper.done());
    MissionOptions bad = by_hand(ReroutePolicy::Robust);
    bad.leg_error_sd = 0.0;
    EXPECT_THROW(MissionSupervisor(d.graph, d.still, d.vehicle, 2600.0, 0, 2, bad), std::invalid_argument);
    bad = by_hand(ReroutePolicy::Robust);
    bad.robust_sigmas = -1.0;
    EXPECT_THROW(MissionSupervisor(d.graph, d.still, d.vehicle, 2600.0, 0, 2, bad), std::invalid_argument);
    EXPECT_EQ(reroute_policy_from_string("robust"), ReroutePolicy::Robust);
    EXPECT_EQ(to_string(ReroutePolicy::Robust), "robust");
}
