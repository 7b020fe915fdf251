// The local path planner against Zermelo problems with known optima, kinematic limits,
// time-varying currents, unreachable legs and its own contract (determinism, logs, warm start).
#include <auvplan/local_planner.hpp>
#include <auvplan/reference_planner.hpp>
#include <auvplan/units.hpp>
#include <auvplan/zermelo.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace auvplan;

namespace {
const Vehicle kFree = Vehicle::unconstrained(1.0);

LocalPathOptions seeded(std::uint64_t seed) {
    LocalPathOptions o;
    o.settings.set_seed(seed);
    return o;
}

void expect_leg(const LocalPath& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    ASSERT_GE(p.points.rows(), 2);
    EXPECT_EQ(p.points.row(0).transpose(), a);
    EXPECT_LT((p.points.row(p.points.rows() - 1).transpose() - b).norm(), 1e-9);
    EXPECT_EQ(p.control_points.row(0).transpose(), a);
    EXPECT_EQ(p.control_points.row(p.control_points.rows() - 1).transpose(), b);
}
}  // namespace

TEST(LocalPlanner, ZermeloCasesWithKnownOptima) {
    for (const auto& c : zermelo_cases()) {
        for (std::uint64_t seed : {0u, 1u}) {
            const LocalPath p = plan_local_path(c.start, c.goal, *c.field, Vehicle::unconstrained(c.speed), seeded(seed));
            SCOPED_TRACE(c.name + ", seed " + std::to_string(seed));
            expect_leg(p, c.start, c.goal);
            EXPECT_EQ(p.status, LocalPathStatus::Feasible) << p.message;
            // Uniform currents: the closed form to 0.1 %; the curved optima to 1 %.
            const bool uniform = c.name.rfind("uniform", 0) == 0;
            EXPECT_LE(p.travel_time, c.optimum * (uniform ? 1.001 : 1.01));
            EXPECT_GE(p.travel_time, c.optimum * (1 - 1e-4));  // no path beats the optimum
            if (c.trap > 0.0) {
                EXPECT_LE(p.travel_time, 3.56);  // Bryson-Ho: past the 3.682 s trap
            }
            if (std::isfinite(p.straight_time)) {
                EXPECT_LE(p.travel_time, p.straight_time * (1 + 1e-12));
            }
        }
    }
}

TEST(LocalPlanner, TenKilometreLegMatchesTheClosedForm) {
    // The same physics at sea scale: a 10 km leg across a uniform 0.8 m/s current at 2.83 m/s.
    const UniformCurrentField field(0.0, 0.8);
    const double V = units::knots_to_mps(5.5);
    const double s = std::sqrt(V * V - 0.8 * 0.8);  // ground speed across the current
    const LocalPath p = plan_local_path({0, 0, 0}, {10000, 0, 50}, field, Vehicle::unconstrained(V));
    EXPECT_EQ(p.status, LocalPathStatus::Feasible);
    EXPECT_NEAR(p.travel_time, std::hypot(10000.0, 50.0) / s, 1e-3 * 10000.0 / s);
}

TEST(LocalPlanner, YawRateLimitIsRespectedAtAHigherTime) {
    const auto cases = zermelo_cases();
    const ZermeloCase& c = cases[3];  // shear to (6, 0): the optimum bends hard at the start
    const LocalPath free = plan_local_path(c.start, c.goal, *c.field, kFree);
    const double fastest_turn = free.states.yaw_rate.cwiseAbs().maxCoeff();
    ASSERT_GT(fastest_turn, 0.05);
    Vehicle limited = kFree;
    limited.yaw_rate_max = 0.3 * fastest_turn;
    const LocalPath p = plan_local_path(c.start, c.goal, *c.field, limited);
    EXPECT_EQ(p.status, LocalPathStatus::Feasible) << p.message;
    EXPECT_EQ(p.violations.yaw_rate, 0.0);
    EXPECT_LE(p.states.yaw_rate.cwiseAbs().maxCoeff(), limited.yaw_rate_max);
    EXPECT_GT(p.travel_time, c.optimum * 1.001);
    EXPECT_LT(p.travel_time, 6.0);  // still better than the straight leg
}

TEST(LocalPlanner, TimeVaryingCurrentIsReadWhenTheVehicleIsThere) {
    // u(t) = 0.01 t along the leg, uniform in space: heading along the leg is optimal, and
    // ∫ (V + 0.01 (t0 + t)) dt = L gives the time in closed form.
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(3, -20, 40), y = Eigen::VectorXd::LinSpaced(3, -20, 20);
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(2, 0, 1000);
    std::vector<Eigen::MatrixXd> u{Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Constant(3, 3, 10.0)};
    std::vector<Eigen::MatrixXd> v{Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 3)};
    const GridCurrentField field(x, y, t, u, v);
    for (double t0 : {0.0, 100.0}) {
        LocalPathOptions o;
        o.problem.cost.start_time = t0;
        const LocalPath p = plan_local_path({0, 0, 0}, {10, 0, 0}, field, kFree, o);
        const double b = 0.01, a = 1.0 + b * t0;
        const double exact = (-a + std::sqrt(a * a + 2.0 * b * 10.0)) / b;
        EXPECT_NEAR(p.travel_time, exact, 1e-3 * exact) << "start_time " << t0;
        EXPECT_NEAR(p.states.time(0), t0, 1e-12);
    }
}

TEST(LocalPlanner, UnreachableLegIsAnOrdinaryOutcome) {
    // A 2 m/s current against a 1 m/s vehicle: nothing gets upstream.
    const UniformCurrentField field(2.0, 0.0);
    LocalPath p;
    ASSERT_NO_THROW(p = plan_local_path({0, 0, 0}, {-10, 0, 0}, field, kFree));
    EXPECT_EQ(p.status, LocalPathStatus::Unreachable);
    EXPECT_FALSE(p.feasible);
    EXPECT_TRUE(std::isinf(p.travel_time));
    EXPECT_TRUE(std::isfinite(p.cost));
    EXPECT_GT(p.violations.current, 0.0);
    EXPECT_NE(p.message.find("current"), std::string::npos) << p.message;
    EXPECT_FALSE(std::isnan(p.travel_time));
    EXPECT_FALSE(std::isnan(p.straight_time));
    // Downstream the same current is no obstacle.
    EXPECT_EQ(plan_local_path({0, 0, 0}, {10, 0, 0}, field, kFree).status, LocalPathStatus::Feasible);
}

TEST(LocalPlanner, SameSeedSamePath) {
    const auto cases = zermelo_cases();
    const ZermeloCase& c = cases.back();
    const LocalPath a = plan_local_path(c.start, c.goal, *c.field, kFree, seeded(5));
    const LocalPath b = plan_local_path(c.start, c.goal, *c.field, kFree, seeded(5));
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.travel_time, b.travel_time);
    EXPECT_EQ(a.log.best, b.log.best);
    EXPECT_EQ(a.seed, 5u);
}

TEST(LocalPlanner, LogHoldsTheConvergenceAndTheViolations) {
    const auto cases = zermelo_cases();
    const ZermeloCase& c = cases[5];
    LocalPathOptions o;
    o.reference_seed = false;  // the paper's FOA alone: the log shows it converge
    o.polish = "";
    Vehicle limited = kFree;
    limited.yaw_rate_max = 0.4;
    const LocalPath p = plan_local_path(c.start, c.goal, *c.field, limited, o);
    const LocalPathLog& log = p.log;
    ASSERT_EQ(log.size(), 101u);  // the initial population and 100 iterations
    for (const auto* series : {&log.best, &log.mean, &log.q25, &log.median, &log.q75, &log.worst, &log.travel_time,
                               &log.surge, &log.sway, &log.pitch, &log.yaw_rate, &log.crab, &log.current})
        EXPECT_EQ(series->size(), log.size());
    for (std::size_t i = 1; i < log.size(); ++i) {
        EXPECT_LE(log.best[i], log.best[i - 1]);
        EXPECT_GT(log.evaluations[i], log.evaluations[i - 1]);
    }
    for (std::size_t i = 0; i < log.size(); ++i) {
        EXPECT_LE(log.best[i], log.q25[i]);
        EXPECT_LE(log.q25[i], log.median[i]);
        EXPECT_LE(log.median[i], log.q75[i]);
        EXPECT_LE(log.q75[i], log.worst[i]);
    }
    EXPECT_EQ(log.yaw_rate.back(), 0.0);
    EXPECT_EQ(p.solver, "foa");
    EXPECT_EQ(p.solver_status, Status::MaxIterations);
}

TEST(LocalPlanner, WarmStartFromAPreviousPath) {
    const auto cases = zermelo_cases();
    const ZermeloCase& c = cases.back();  // Bryson-Ho
    const LocalPath first = plan_local_path(c.start, c.goal, *c.field, kFree);
    LocalPathOptions o;
    o.initial_path = first.points;
    o.reference_seed = false;
    o.settings.foa.iterations = 5;
    const LocalPath again = plan_local_path(c.start, c.goal, *c.field, kFree, o);
    EXPECT_LE(again.travel_time, first.travel_time * (1 + 1e-3));
    // Without the warm start, 5 iterations from the straight leg stay far from the optimum.
    o.initial_path.resize(0, 3);
    o.polish = "";
    EXPECT_GT(plan_local_path(c.start, c.goal, *c.field, kFree, o).travel_time, first.travel_time * 1.001);
}

TEST(LocalPlanner, NloptSolversForComparison) {
    const auto cases = zermelo_cases();
    const ZermeloCase& c = cases[4];
    for (const char* solver : {"nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX"}) {
        LocalPathOptions o;
        o.solver = solver;
        const LocalPath p = plan_local_path(c.start, c.goal, *c.field, kFree, o);
        EXPECT_EQ(p.solver, solver);
        EXPECT_EQ(p.status, LocalPathStatus::Feasible);
        EXPECT_LE(p.travel_time, c.optimum * 1.01) << solver;
        EXPECT_FALSE(p.log.best.empty());
    }
}

TEST(LocalPlanner, PaperCostModelTimesTheLengthAtTheVehicleSpeed) {
    LocalPathOptions o;
    o.problem.cost.model = CostModel::Paper;
    const LocalPath p = plan_local_path({0, 0, 0}, {30, 40, 0}, UniformCurrentField(0.3, 0.0), kFree, o);
    EXPECT_EQ(p.status, LocalPathStatus::Feasible);
    EXPECT_NEAR(p.travel_time, 50.0, 1e-6);  // eq. 5: T = length / |v|, shortest = straight
    EXPECT_NEAR(p.length, 50.0, 1e-6);
}

TEST(LocalPlanner, PathStaysInTheMapAndTheDepthWindow) {
    // A leg along the map's edge through a current that pushes it out: the map holds it.
    LocalPathOptions o;
    o.problem.map.y_min = 0.0;
    o.problem.map.y_max = 100.0;
    o.problem.map.z_min = 0.0;
    o.problem.map.z_max = 20.0;
    o.problem.depth_margin = 5.0;
    const LinearShearField shear(0.5);  // faster water at larger y: the fastest path leaves the map
    const LocalPath p = plan_local_path({0, 0, 10}, {6, 0, 12}, shear, kFree, o);
    EXPECT_EQ(p.status, LocalPathStatus::Feasible);
    EXPECT_GE(p.points.col(1).minCoeff(), -1e-12);
    EXPECT_GE(p.points.col(2).minCoeff(), 5.0 - 1e-9);
    EXPECT_LE(p.points.col(2).maxCoeff(), 17.0 + 1e-9);
    EXPECT_EQ(p.x.size(), 3 * o.problem.control_points);
    EXPECT_LT(p.travel_time, 6.0);
}

TEST(LocalPlanner, RejectsBadInput) {
    const UniformCurrentField field(0.0, 0.0);
    EXPECT_THROW(plan_local_path({1, 2, 3}, {1, 2, 3}, field, kFree), std::invalid_argument);
    EXPECT_THROW(plan_local_path({NAN, 0, 0}, {1, 2, 3}, field, kFree), std::invalid_argument);
    auto with = [](auto edit) {
        LocalPathOptions o;
        edit(o);
        return o;
    };
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.solver = "simplex"; })), std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.polish = "foa"; })), std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.problem.control_points = 0; })),
                 std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.problem.samples = 2; })), std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.problem.cross_margin = -1; })),
                 std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.settings.foa.population = 1; })),
                 std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.output_samples = 1; })), std::invalid_argument);
    EXPECT_THROW(LocalPathPlanner(with([](LocalPathOptions& o) { o.problem.map.x_min = 5, o.problem.map.x_max = 1; })),
                 std::invalid_argument);
    LocalPathOptions outside;
    outside.problem.map.x_max = 0.5;
    EXPECT_THROW(plan_local_path({0, 0, 0}, {1, 0, 0}, field, kFree, outside), std::invalid_argument);
    try {
        LocalPathOptions o;
        o.problem.samples = 2;
        LocalPathPlanner{o};
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("samples = 2"), std::string::npos) << e.what();
    }
}

namespace {
/// Strong Lamb vortices (peak 1.2-2 times the vehicle speed) on and near the straight leg
/// (0, 0) -> (length, 0): the current bars the straight line and the way round is not obvious.
LambVortexField barrier_field(std::uint64_t seed, double& length) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const int k = 2 + static_cast<int>(u01(rng) * 3);
    length = 5000.0 + 4000.0 * u01(rng);
    Eigen::MatrixX2d centers(k, 2);
    Eigen::VectorXd radii(k), circulation(k);
    const double a = LambVortexField::peak_radius_ratio(), speed = Vehicle::paper().speed;
    for (int i = 0; i < k; ++i) {
        centers(i, 0) = length * (0.25 + 0.5 * (i + u01(rng)) / k);
        centers(i, 1) = 600.0 * (u01(rng) - 0.5);
        radii(i) = 500.0 + 500.0 * u01(rng);
        const double peak = (1.2 + 0.8 * u01(rng)) * speed * (u01(rng) < 0.5 ? -1.0 : 1.0);
        circulation(i) = peak * 2.0 * units::kPi * a * radii(i) / (1.0 - std::exp(-a * a));
    }
    return LambVortexField(centers, radii, circulation);
}
}  // namespace

TEST(LocalPlanner, CurrentBarrierAcrossTheStraightLegIsFlownRound) {
    // A case the planner once flew 22 % slower than the fine lattice (trapped on the wrong side
    // of the vortices from every seed), then seeded fields of the same kind: the global stage
    // must bring each within 1 % of a fine lattice reference.
    std::vector<std::pair<LambVortexField, double>> cases;
    Eigen::MatrixX2d centers(3, 2);
    centers << 3596.1, 345.0, 4659.5, -709.6, 6035.1, 368.6;
    cases.emplace_back(LambVortexField(centers, Eigen::Vector3d(572.7, 703.3, 955.0),
                                       Eigen::Vector3d(19695.8, 36403.2, -40764.6)),
                       8272.5);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        double length = 0.0;
        LambVortexField field = barrier_field(seed, length);
        cases.emplace_back(std::move(field), length);
    }
    const Vehicle v = Vehicle::paper();
    ReferencePlannerOptions fine;
    fine.grid_cells = 256;
    fine.stencil_radius = 4;
    for (std::size_t c = 0; c < cases.size(); ++c) {
        SCOPED_TRACE("case " + std::to_string(c));
        const Eigen::Vector3d a(0, 0, 10), b(cases[c].second, 0, 10);
        const double reference = plan_reference_path(a, b, cases[c].first, v.speed, fine).travel_time;
        ASSERT_TRUE(std::isfinite(reference));
        for (std::uint64_t seed : {1u, 2u}) {
            const LocalPath p = plan_local_path(a, b, cases[c].first, v, seeded(seed));
            EXPECT_EQ(p.status, LocalPathStatus::Feasible) << p.message;
            EXPECT_LE(p.travel_time, 1.01 * reference) << "seed " << seed;
        }
    }
}
