// The reference planner against analytic optima (Zermelo problems with known solutions).
#include <auvplan/kinematics.hpp>
#include <auvplan/reference_planner.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace auvplan;

namespace {
/// u = 0.5 y, v = 0.
class Shear final : public CurrentField {
public:
    using CurrentField::velocity;
    Velocity2 velocity(double, double y, double, double) const override { return {0.5 * y, 0.0}; }
};

/// Bryson & Ho: c = (y w, -x w), w = exp(-x² - y² + 0.25).
class BrysonHo final : public CurrentField {
public:
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double, double) const override {
        const double w = std::exp(-x * x - y * y + 0.25);
        return {y * w, -x * w};
    }
};

double plan(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const CurrentField& f,
            ReferencePlannerOptions o = {}) {
    const auto r = plan_reference_path(a, b, f, 1.0, o);
    EXPECT_TRUE(r.reachable) << r.message;
    EXPECT_EQ(r.points.row(0).transpose(), a);
    EXPECT_EQ(r.points.row(r.points.rows() - 1).transpose(), b);
    return r.travel_time;
}
}  // namespace

TEST(ReferencePlanner, UniformCurrentGivesTheStraightLeg) {
    for (const auto& [cu, cv, x, y, t] : std::vector<std::tuple<double, double, double, double, double>>{
             {0.5, 0, 10, 0, 6.666667}, {0.5, 0, 0, 10, 11.547005}, {0.5, 0, -10, 0, 20.0},
             {0.5, 0, 10, 10, 10.971675}, {0.3, 0.4, 10, 0, 8.220202}}) {
        const UniformCurrentField f(cu, cv);
        EXPECT_NEAR(plan({0, 0, 0}, {x, y, 0}, f), t, 1e-3 * t) << x << "," << y;
    }
    // The same at 10 km scale.
    const UniformCurrentField f(0.5, 0.0);
    EXPECT_NEAR(plan({0, 0, 0}, {7000, 7000, 0}, f), 7680.1725, 1e-3 * 7680.1725);
}

TEST(ReferencePlanner, LinearShear) {
    const Shear f;
    EXPECT_NEAR(plan({0, 0, 0}, {6, 0, 0}, f), 4.939092, 0.01 * 4.939092);
    EXPECT_NEAR(plan({0, 0, 0}, {5, 2, 0}, f), 3.573546, 0.01 * 3.573546);
}

TEST(ReferencePlanner, LambVortexAtTheStart) {
    for (double gamma : {10.0, 50.0}) {
        const LambVortexField f(Eigen::MatrixX2d::Zero(1, 2), Eigen::VectorXd::Constant(1, 2.0),
                                Eigen::VectorXd::Constant(1, gamma));
        // Stated accuracy (docs/reference_planner.md): 0.1 % for the slow vortex; 7 % when the vortex
        // outruns the vehicle and the fastest track is a tight spiral the lattice moves cannot follow.
        EXPECT_NEAR(plan({0, 0, 0}, {3, 4, 0}, f), 5.0, (gamma < 20.0 ? 0.001 : 0.07) * 5.0) << gamma;
    }
}

TEST(ReferencePlanner, BrysonHoGlobalOptimum) {
    const BrysonHo f;
    ReferencePlannerOptions o;
    o.window_margin = 1.0;  // the global optimum loops well outside the start-goal box
    EXPECT_LE(plan({-2, 0, 0}, {0.5, -1.6, 0}, f, o), 3.56);
}

TEST(ReferencePlanner, UnreachableIsAnOutcomeWithAReason) {
    const UniformCurrentField f(3.0, 0.0);
    const auto r = plan_reference_path({0, 0, 0}, {-10, 0, 0}, f, 1.0);
    EXPECT_FALSE(r.reachable);
    EXPECT_TRUE(std::isinf(r.travel_time));
    EXPECT_NE(r.message.find("current beats the vehicle"), std::string::npos);
}

TEST(ReferencePlanner, RejectsBadInput) {
    const UniformCurrentField f(0, 0);
    ReferencePlannerOptions o;
    o.grid_cells = 1;
    EXPECT_THROW(plan_reference_path({0, 0, 0}, {1, 0, 0}, f, 1.0, o), std::invalid_argument);
    EXPECT_THROW(plan_reference_path({0, 0, 0}, {1, 0, 0}, f, 0.0), std::invalid_argument);
    EXPECT_THROW(plan_reference_path({0, 0, 0}, {0, 0, 0}, f, 1.0), std::invalid_argument);
}
