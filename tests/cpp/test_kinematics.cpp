#include <auvplan/bspline.hpp>
#include <auvplan/kinematics.hpp>
#include <auvplan/units.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace auvplan;

namespace {
double leg(double cu, double cv, double x, double y) {
    return straight_leg_time({0, 0, 0}, {x, y, 0}, UniformCurrentField(cu, cv), 1.0);
}
Eigen::MatrixX3d line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int m) {
    Eigen::MatrixX3d p(m, 3);
    for (int i = 0; i < m; ++i) p.row(i) = (a + (b - a) * (double(i) / (m - 1))).transpose();
    return p;
}
}  // namespace

TEST(Kinematics, ZermeloStraightLegsInUniformCurrent) {
    EXPECT_NEAR(leg(0.5, 0, 10, 0), 6.666667, 1e-6);
    EXPECT_NEAR(leg(0.5, 0, 0, 10), 11.547005, 1e-6);
    EXPECT_NEAR(leg(0.5, 0, -10, 0), 20.0, 1e-9);
    EXPECT_NEAR(leg(0.5, 0, 10, 10), 10.971675, 1e-6);
    EXPECT_NEAR(leg(0.3, 0.4, 10, 0), 8.220202, 1e-6);
    EXPECT_TRUE(std::isinf(leg(2.0, 0, -10, 0)));
    EXPECT_TRUE(std::isinf(leg(2.0, 0, 0, 10)));
    EXPECT_TRUE(std::isfinite(leg(2.0, 0, 10, 0)));  // downstream is fine
}

TEST(Kinematics, InfeasibleLegHasFiniteOrderedCost) {
    const UniformCurrentField f(2.0, 0.0);
    const auto v = Vehicle::unconstrained(1.0);
    const auto a = evaluate_path(line({0, 0, 0}, {0, 10, 0}, 5), f, v);
    EXPECT_FALSE(a.feasible);
    EXPECT_TRUE(std::isinf(a.travel_time));
    EXPECT_TRUE(std::isfinite(a.cost));
    EXPECT_NEAR(a.violations.current, std::sqrt(4.0) - 1.0, 1e-12);
    const auto b = evaluate_path(line({0, 0, 0}, {0, 10, 0}, 5), UniformCurrentField(3.0, 0.0), v);
    EXPECT_GT(b.cost, a.cost);  // a stronger cross current is worse
}

TEST(Kinematics, StatesInUniformCrossCurrent) {
    // Northward track, eastward current 0.6, V = 1: ground speed 0.8, heading crabbed west.
    const auto e = evaluate_path(line({0, 0, 0}, {0, 80, 0}, 9), UniformCurrentField(0.6, 0.0),
                                 Vehicle::unconstrained(1.0));
    EXPECT_NEAR(e.travel_time, 100.0, 1e-9);
    EXPECT_NEAR(e.length, 80.0, 1e-12);
    EXPECT_TRUE(e.feasible);
    EXPECT_DOUBLE_EQ(e.cost, e.travel_time);
    for (int k = 0; k < 9; ++k) {
        EXPECT_NEAR(e.states.time(k), 12.5 * k, 1e-9);
        EXPECT_NEAR(e.states.ground_velocity(k, 1), 0.8, 1e-12);
        EXPECT_NEAR(e.states.water_velocity.row(k).norm(), 1.0, 1e-12);
        EXPECT_NEAR(e.states.water_velocity(k, 0), -0.6, 1e-12);
        EXPECT_NEAR(e.states.yaw(k), std::atan2(0.8, -0.6), 1e-12);
        EXPECT_NEAR(e.states.yaw_rate(k), 0.0, 1e-12);
    }
}

TEST(Kinematics, CrabLimitIsOptional) {
    Vehicle v = Vehicle::unconstrained(1.0);
    const auto pts = line({0, 0, 0}, {0, 80, 0}, 9);
    const UniformCurrentField f(0.6, 0.0);
    EXPECT_EQ(evaluate_path(pts, f, v).violations.crab, 0.0);
    v.crab_angle_max = units::deg_to_rad(10.0);
    const auto e = evaluate_path(pts, f, v);
    EXPECT_NEAR(e.violations.crab, std::asin(0.6) - units::deg_to_rad(10.0), 1e-9);
    EXPECT_FALSE(e.feasible);
}

TEST(Kinematics, PitchAndYawRateLimits) {
    Vehicle v = Vehicle::paper();
    v.surge_max = v.sway_max = Vehicle::kInf;
    const UniformCurrentField still(0, 0);
    // A 30° climb (z decreases = nose up) breaks the 20° pitch limit by 10°.
    const auto climb = evaluate_path(line({0, 0, 100}, {100 * std::cos(M_PI / 6), 0, 100 - 100 * std::sin(M_PI / 6)}, 5),
                                     still, v);
    EXPECT_NEAR(climb.states.pitch(2), M_PI / 6, 1e-12);
    EXPECT_NEAR(climb.violations.pitch, M_PI / 6 - v.pitch_max, 1e-12);
    // A circle of radius R flown at V turns at V/R: R = 5 m at 2.83 m/s gives ~32 °/s.
    const int m = 721;
    Eigen::MatrixX3d c(m, 3);
    for (int k = 0; k < m; ++k) c.row(k) << 5 * std::cos(k * M_PI / 360), 5 * std::sin(k * M_PI / 360), 0;
    for (auto model : {CostModel::Physical, CostModel::Paper}) {
        PathCostOptions o;
        o.model = model;
        const auto e = evaluate_path(c, still, v, o);
        EXPECT_NEAR(e.states.yaw_rate(m / 2), v.speed / 5.0, 1e-3 * v.speed / 5.0);
        EXPECT_NEAR(e.violations.yaw_rate, v.speed / 5.0 - v.yaw_rate_max, 1e-3);
        EXPECT_NEAR(e.cost, e.travel_time + o.weight_yaw_rate * e.violations.yaw_rate, 1e-9);
    }
}

TEST(Kinematics, PaperModelIsEquationSixLiterally) {
    const Vehicle v = Vehicle::paper();
    PathCostOptions o;
    o.model = CostModel::Paper;
    const UniformCurrentField f(0.4, -0.1);
    const auto e = evaluate_path(line({0, 0, 0}, {1000, 0, 0}, 11), f, v, o);
    EXPECT_NEAR(e.travel_time, 1000 / v.speed, 1e-9);  // current does not change T in eq. 6-7
    EXPECT_NEAR(e.states.ground_velocity(3, 0), v.speed + 0.4, 1e-12);
    EXPECT_NEAR(e.states.ground_velocity(3, 1), -0.1, 1e-12);
    EXPECT_NEAR(e.violations.surge, v.speed + 0.4 - v.surge_max, 1e-12);
    EXPECT_EQ(e.violations.sway, 0.0);
    // Heading north violates the literal sway limit: v_y = V + v_c.
    const auto north = evaluate_path(line({0, 0, 0}, {0, 1000, 0}, 11), f, v, o);
    EXPECT_NEAR(north.violations.sway, v.speed - 0.1 - v.sway_max, 1e-12);
    EXPECT_FALSE(north.feasible);
}

TEST(Kinematics, TimeVaryingFieldIsReadWhenTheVehicleIsThere) {
    // Current +0.5 east for t < 50 s, then flips to -0.5 (linear ramp between 49 and 51 s).
    Eigen::VectorXd x(2), y(2), t(4);
    x << -1e3, 1e3;
    y << -1e3, 1e3;
    t << 0, 49, 51, 1e4;
    std::vector<Eigen::MatrixXd> u{Eigen::MatrixXd::Constant(2, 2, 0.5), Eigen::MatrixXd::Constant(2, 2, 0.5),
                                   Eigen::MatrixXd::Constant(2, 2, -0.5), Eigen::MatrixXd::Constant(2, 2, -0.5)};
    std::vector<Eigen::MatrixXd> v(4, Eigen::MatrixXd::Zero(2, 2));
    const GridCurrentField g(x, y, t, u, v);
    const auto pts = line({0, 0, 0}, {150, 0, 0}, 1501);
    const auto e = evaluate_path(pts, g, Vehicle::unconstrained(1.0));
    // 75 m at 1.5 m/s takes 50 s, the remaining 75 m at 0.5 m/s 150 s: 200 s in all (the 2 s
    // ramp changes this by well under a second).
    EXPECT_NEAR(e.travel_time, 200.0, 1.0);
    PathCostOptions late;
    late.start_time = 100.0;  // all in the adverse current
    EXPECT_NEAR(evaluate_path(pts, g, Vehicle::unconstrained(1.0), late).travel_time, 300.0, 1e-6);
}

TEST(Kinematics, RejectsBadInput) {
    const UniformCurrentField f(0, 0);
    const Vehicle v;
    EXPECT_THROW(evaluate_path(Eigen::MatrixX3d::Zero(1, 3), f, v), std::invalid_argument);
    EXPECT_THROW(evaluate_path(Eigen::MatrixX3d::Zero(3, 3), f, v), std::invalid_argument);
    EXPECT_THROW(cost_model_from_string("fast"), std::invalid_argument);
    PathCostOptions o;
    o.weight_pitch = -1;
    EXPECT_THROW(evaluate_path(line({0, 0, 0}, {1, 0, 0}, 3), f, v, o), std::invalid_argument);
}

TEST(Kinematics, PathCostEqualsEvaluatePath) {
    // The planners' lean evaluation must give evaluate_path's numbers, limits binding or not.
    const LambVortexField field(Eigen::MatrixX2d::Zero(1, 2), Eigen::VectorXd::Constant(1, 3.0),
                                Eigen::VectorXd::Constant(1, 12.0));
    Vehicle tight = Vehicle::paper();
    tight.speed = 1.0;
    tight.yaw_rate_max = 0.05;
    tight.pitch_max = 0.1;
    tight.crab_angle_max = 0.2;
    const Vehicle strong = Vehicle::unconstrained(0.3);  // the vortex peaks at 0.41 m/s: some segments unreachable
    std::uint64_t state = 7;
    auto next = [&] { state = state * 6364136223846793005ULL + 1442695040888963407ULL; return double(state >> 11) * 0x1.0p-53; };
    for (int trial = 0; trial < 30; ++trial) {
        Eigen::MatrixX3d p(25, 3);
        for (int k = 0; k < p.rows(); ++k)
            p.row(k) << -6 + 0.5 * k + next(), -3 + 6 * next(), 5 * next();
        for (const Vehicle& v : {tight, strong, Vehicle::unconstrained(1.0)})
            for (CostModel model : {CostModel::Physical, CostModel::Paper}) {
                PathCostOptions o;
                o.model = model;
                const PathEvaluation full = evaluate_path(p, field, v, o);
                const PathCost lean = path_cost(p, field, v, o);
                EXPECT_EQ(std::isinf(full.travel_time), std::isinf(lean.travel_time));
                if (std::isfinite(full.travel_time)) {
                    EXPECT_NEAR(lean.travel_time, full.travel_time, 1e-12 * full.travel_time);
                }
                EXPECT_NEAR(lean.cost, full.cost, 1e-10 * full.cost);
                EXPECT_EQ(lean.feasible, full.feasible);
                EXPECT_NEAR(lean.violations.yaw_rate, full.violations.yaw_rate, 1e-12);
                EXPECT_NEAR(lean.violations.pitch, full.violations.pitch, 1e-12);
                EXPECT_NEAR(lean.violations.crab, full.violations.crab, 1e-12);
                EXPECT_NEAR(lean.violations.current, full.violations.current, 1e-12);
                EXPECT_NEAR(lean.violations.surge, full.violations.surge, 1e-12);
                EXPECT_NEAR(lean.violations.sway, full.violations.sway, 1e-12);
                // And the states explain the violations.
                if (std::isfinite(v.yaw_rate_max)) {
                    EXPECT_NEAR(full.violations.yaw_rate,
                                std::max(0.0, full.states.yaw_rate.cwiseAbs().maxCoeff() - v.yaw_rate_max), 1e-12);
                }
                if (std::isfinite(v.pitch_max)) {
                    EXPECT_NEAR(full.violations.pitch,
                                std::max(0.0, full.states.pitch.cwiseAbs().maxCoeff() - v.pitch_max), 1e-12);
                }
            }
    }
}
