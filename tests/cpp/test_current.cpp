#include <auvplan/current.hpp>
#include <auvplan/error.hpp>
#include <auvplan/kinematics.hpp>
#include <auvplan/vehicle.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace auvplan;

TEST(LambVortex, GroundTruthAtRadius) {
    // Γ = 10 m²/s, ρ = 2 m at the origin: at (2, 0), v = Γ/(2π·2)(1 - e^-1).
    const LambVortexField f(Eigen::MatrixX2d::Zero(1, 2), Eigen::VectorXd::Constant(1, 2.0),
                            Eigen::VectorXd::Constant(1, 10.0));
    const Velocity2 c = f.velocity(2.0, 0.0, 0.0, 0.0);
    EXPECT_NEAR(c.x(), 0.0, 1e-15);
    EXPECT_NEAR(c.y(), 0.503026, 1e-6);
    EXPECT_EQ(f.velocity(0.0, 0.0, 0.0, 0.0), Velocity2::Zero());
    // Continuous at the centre: tiny offsets give tiny speeds (solid-body core).
    EXPECT_LT(f.velocity(1e-9, 0.0, 0.0, 0.0).norm(), 1e-9);
}

TEST(LambVortex, PeakSpeedAndRadius) {
    EXPECT_NEAR(LambVortexField::peak_radius_ratio() * 2.0, 2.24181, 1e-5);
    EXPECT_NEAR(LambVortexField::single_vortex_peak_speed(2.0, 10.0), 0.507842, 1e-6);
    // Brute-force scan agrees with the closed form.
    const LambVortexField f(Eigen::MatrixX2d::Zero(1, 2), Eigen::VectorXd::Constant(1, 2.0),
                            Eigen::VectorXd::Constant(1, 10.0));
    double best = 0, best_r = 0;
    for (double r = 0.01; r < 8.0; r += 1e-4) {
        const double s = f.velocity(r, 0, 0, 0).norm();
        if (s > best) { best = s; best_r = r; }
    }
    EXPECT_NEAR(best, 0.507842, 1e-6);
    EXPECT_NEAR(best_r, 2.24181, 1e-3);
}

TEST(LambVortex, SuperpositionAndSign) {
    Eigen::MatrixX2d centers(2, 2);
    centers << 0, 0, 100, 0;
    const LambVortexField pair(centers, Eigen::Vector2d(10, 10), Eigen::Vector2d(50, -50));
    const LambVortexField a(centers.topRows(1), Eigen::VectorXd::Constant(1, 10), Eigen::VectorXd::Constant(1, 50));
    const LambVortexField b(centers.bottomRows(1), Eigen::VectorXd::Constant(1, 10), Eigen::VectorXd::Constant(1, -50));
    const Velocity2 sum = a.velocity(30, 20, 0, 0) + b.velocity(30, 20, 0, 0);
    EXPECT_NEAR((pair.velocity(30, 20, 0, 0) - sum).norm(), 0.0, 1e-15);
    // Positive Γ turns anticlockwise: north of the centre the flow goes west.
    EXPECT_LT(a.velocity(0, 5, 0, 0).x(), 0.0);
}

TEST(LambVortex, RandomIsSeededAndScaled) {
    LambVortexOptions o;
    o.seed = 3;
    const auto f1 = LambVortexField::random(o), f2 = LambVortexField::random(o);
    EXPECT_EQ(f1.centers(), f2.centers());
    EXPECT_EQ(f1.circulations(), f2.circulations());
    o.seed = 4;
    EXPECT_NE(LambVortexField::random(o).centers(), f1.centers());
    EXPECT_EQ(f1.centers().rows(), 11);
    double peak = 0;
    for (int j = 0; j < 100; ++j)
        for (int i = 0; i < 100; ++i)
            peak = std::max(peak, f1.velocity(10000.0 * i / 99, 10000.0 * j / 99, 0, 0).norm());
    EXPECT_NEAR(peak, o.peak_speed_ratio * o.vehicle_speed, 1e-9);
    for (Eigen::Index i = 0; i < f1.radii().size(); ++i) {
        EXPECT_GE(f1.radii()(i), o.radius_min);
        EXPECT_LE(f1.radii()(i), o.radius_max);
    }
    o.radius_max = 10.0;
    EXPECT_THROW(LambVortexField::random(o), std::invalid_argument);
}

TEST(Uniform, EverywhereTheSame) {
    const UniformCurrentField f(0.3, -0.2);
    EXPECT_EQ(f.velocity(1e4, -5, 30, 100), Velocity2(0.3, -0.2));
    Eigen::MatrixXd pts(3, 2);
    pts << 0, 0, 1, 1, 2, 2;
    const Eigen::MatrixX2d v = f.velocity(pts, 0.0);
    EXPECT_EQ(v.rows(), 3);
    EXPECT_EQ(v(2, 1), -0.2);
    EXPECT_THROW(UniformCurrentField(std::nan(""), 0), std::invalid_argument);
}

namespace {
// A linear field u = 0.1 + 0.01 x - 0.02 y, v = -0.3 + 0.005 x + 0.03 y.
double lin_u(double x, double y) { return 0.1 + 0.01 * x - 0.02 * y; }
double lin_v(double x, double y) { return -0.3 + 0.005 * x + 0.03 * y; }

GridCurrentField linear_grid(OutOfDomain policy = OutOfDomain::Clamp) {
    Eigen::VectorXd x(5), y(4);
    x << 0, 1, 2.5, 4, 10;  // rectilinear, unevenly spaced
    y << -3, 0, 2, 7;
    Eigen::MatrixXd u(4, 5), v(4, 5);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) {
            u(j, i) = lin_u(x(i), y(j));
            v(j, i) = lin_v(x(i), y(j));
        }
    return GridCurrentField(x, y, u, v, policy);
}
}  // namespace

TEST(Grid, ReproducesLinearFieldExactly) {
    const GridCurrentField g = linear_grid();
    for (double x : {0.0, 0.3, 1.7, 3.99, 9.5, 10.0})
        for (double y : {-3.0, -1.1, 0.5, 6.9}) {
            const Velocity2 c = g.velocity(x, y, 0, 0);
            EXPECT_NEAR(c.x(), lin_u(x, y), 1e-13);
            EXPECT_NEAR(c.y(), lin_v(x, y), 1e-13);
        }
}

TEST(Grid, OutOfDomainPolicies) {
    EXPECT_NEAR(linear_grid().velocity(-5, 1, 0, 0).x(), lin_u(0, 1), 1e-13);  // clamp
    EXPECT_NEAR(linear_grid().velocity(20, 9, 0, 0).y(), lin_v(10, 7), 1e-13);
    EXPECT_EQ(linear_grid(OutOfDomain::Zero).velocity(-5, 1, 0, 0), Velocity2::Zero());
    EXPECT_THROW(linear_grid(OutOfDomain::Error).velocity(-5, 1, 0, 0), DomainError);
    EXPECT_NO_THROW(linear_grid(OutOfDomain::Error).velocity(5, 1, 0, 0));
}

TEST(Grid, TimeIsLinearBetweenSnapshots) {
    Eigen::VectorXd x(2), y(2), t(2);
    x << 0, 1;
    y << 0, 1;
    t << 0, 100;
    std::vector<Eigen::MatrixXd> u{Eigen::MatrixXd::Constant(2, 2, 1.0), Eigen::MatrixXd::Constant(2, 2, 3.0)};
    std::vector<Eigen::MatrixXd> v{Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Constant(2, 2, -1.0)};
    const GridCurrentField g(x, y, t, u, v);
    EXPECT_FALSE(g.is_steady());
    EXPECT_NEAR(g.velocity(0.5, 0.5, 0, 25).x(), 1.5, 1e-14);
    EXPECT_NEAR(g.velocity(0.5, 0.5, 0, 25).y(), -0.25, 1e-14);
    EXPECT_NEAR(g.velocity(0.5, 0.5, 0, 500).x(), 3.0, 1e-14);  // clamped in time
    const GridCurrentField z(x, y, t, u, v, OutOfDomain::Zero);
    EXPECT_EQ(z.velocity(0.5, 0.5, 0, -1), Velocity2::Zero());
}

TEST(Grid, ConstructionRejectsBadInput) {
    Eigen::VectorXd x(3), y(2);
    x << 0, 1, 2;
    y << 0, 1;
    const Eigen::MatrixXd ok = Eigen::MatrixXd::Zero(2, 3);
    auto message = [&](auto make) {
        try {
            make();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    Eigen::VectorXd bad_x = x;
    bad_x(2) = 0.5;
    EXPECT_NE(message([&] { GridCurrentField(bad_x, y, ok, ok); }).find("x[2]"), std::string::npos);
    bad_x(2) = std::nan("");
    EXPECT_NE(message([&] { GridCurrentField(bad_x, y, ok, ok); }).find("x[2]"), std::string::npos);
    Eigen::MatrixXd inf_u = ok;
    inf_u(1, 1) = std::numeric_limits<double>::infinity();
    EXPECT_NE(message([&] { GridCurrentField(x, y, inf_u, ok); }).find("u[1,1]"), std::string::npos);
    EXPECT_NE(message([&] { GridCurrentField(x, y, ok, Eigen::MatrixXd::Zero(3, 2)); }).find("v.shape"),
              std::string::npos);
    Eigen::VectorXd z(2), t(1);
    z << 10, 5;  // not increasing
    t << 0;
    EXPECT_NE(message([&] { GridCurrentField(x, y, z, t, {ok, ok}, {ok, ok}); }).find("z[1]"), std::string::npos);
    z << 5, 10;
    EXPECT_NE(message([&] { GridCurrentField(x, y, z, t, {ok}, {ok, ok}); }).find("t.size * z.size"),
              std::string::npos);
}

TEST(Grid, NaNMeansNoWaterAndIsForbidden) {
    // Land in the east half of a 3 x 3 grid: the current there is NaN, and a leg across it cannot
    // be flown (infinite time, a current violation), while one in the west is untouched.
    Eigen::VectorXd x(3), y(3);
    x << 0, 1000, 2000;
    y << 0, 1000, 2000;
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(3, 3);
    u.col(2).setConstant(std::nan(""));
    const GridCurrentField g(x, y, u, Eigen::MatrixXd::Zero(3, 3));
    EXPECT_TRUE(std::isnan(g.velocity(1500, 500, 0, 0).x()));
    EXPECT_EQ(g.velocity(500, 500, 0, 0), Velocity2::Zero());
    const Vehicle vehicle = Vehicle::unconstrained(2.0);
    Eigen::MatrixX3d across(2, 3), west(2, 3);
    across << 100, 500, 0, 1900, 500, 0;
    west << 100, 100, 0, 900, 1900, 0;
    const PathCost land = path_cost(across, g, vehicle, {});
    EXPECT_TRUE(std::isinf(land.travel_time));
    EXPECT_DOUBLE_EQ(land.violations.current, 2.0);
    EXPECT_NEAR(path_cost(west, g, vehicle, {}).travel_time, std::hypot(800.0, 1800.0) / 2.0, 1e-9);
}

TEST(Grid, DepthLevelsAreInterpolatedAtTheVehiclesDepth) {
    // u = 0.1 * depth at levels 0, 50, 200 m, and v = 1 (t = 0) or 3 (t = 100 s): linear in depth
    // between levels, the nearest level outside them, linear in time on top.
    Eigen::VectorXd x(2), y(2), z(3), t(2);
    x << 0, 100;
    y << 0, 100;
    z << 0, 50, 200;
    t << 0, 100;
    std::vector<Eigen::MatrixXd> u, v;
    for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 3; ++l) {
            u.push_back(Eigen::MatrixXd::Constant(2, 2, 0.1 * z(l)));
            v.push_back(Eigen::MatrixXd::Constant(2, 2, 1.0 + 2.0 * k));
        }
    const GridCurrentField g(x, y, z, t, u, v);
    EXPECT_EQ(g.z().size(), 3);
    EXPECT_NEAR(g.velocity(50, 50, 25, 0).x(), 2.5, 1e-12);
    EXPECT_NEAR(g.velocity(50, 50, 125, 0).x(), 12.5, 1e-12);
    EXPECT_NEAR(g.velocity(50, 50, -5, 0).x(), 0.0, 1e-12);    // above the first level
    EXPECT_NEAR(g.velocity(50, 50, 900, 0).x(), 20.0, 1e-12);  // below the last
    EXPECT_NEAR(g.velocity(50, 50, 125, 25).y(), 1.5, 1e-12);
    EXPECT_NEAR(g.velocity(50, 50, 125, 25).x(), 12.5, 1e-12);
}

TEST(Grid, LandIsTheNearestNodeAndNearCoastsOnlyWetCornersCount) {
    // 1 km grid, land at node x = 2000, y = 2000; u = x / 1000 elsewhere.
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, 0.0, 4000.0), y = x;
    Eigen::MatrixXd u(5, 5), v = Eigen::MatrixXd::Zero(5, 5);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) u(j, i) = i;
    u(2, 2) = std::nan("");
    const GridCurrentField g(x, y, u, v);
    EXPECT_TRUE(g.has_gaps());
    EXPECT_TRUE(std::isnan(g.velocity(2000, 2000, 0, 0).x()));
    EXPECT_TRUE(std::isnan(g.velocity(2400, 1600, 0, 0).x()));
    // Nearer the wet node (3000, 2000): the cell's wet corners (3000, 2000) = 3, (2000, 3000) = 2 and
    // (3000, 3000) = 3, their bilinear weights renormalised.
    const double fx = 0.6, fy = 0.2;
    const double w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
    EXPECT_NEAR(g.velocity(2600, 2200, 0, 0).x(), (3 * w10 + 2 * w01 + 3 * w11) / (w10 + w01 + w11), 1e-12);
    // Cells with four wet corners are untouched.
    EXPECT_NEAR(g.velocity(500, 3500, 0, 0).x(), 0.5, 1e-12);
}

TEST(Grid, ErrorPolicyIsNoDataForThePlanners) {
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(3, 0.0, 2000.0), y = x;
    const GridCurrentField g(x, y, Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 3), OutOfDomain::Error);
    EXPECT_THROW(g.velocity(-5, 1, 0, 0), DomainError);
    EXPECT_TRUE(std::isnan(g.sample(-5, 1, 0, 0).x()));
    EXPECT_TRUE(g.has_gaps());
    EXPECT_FALSE(GridCurrentField(x, y, Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 3)).has_gaps());
}
