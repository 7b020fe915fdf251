#include <auvplan/curvilinear_current.hpp>
#include <auvplan/error.hpp>
#include <auvplan/kinematics.hpp>
#include <auvplan/local_planner.hpp>
#include <auvplan/mission.hpp>
#include <auvplan/vehicle.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace auvplan;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// An affine grid: node (i, j) at origin + i * e1 + j * e2 (rotated 40°, sheared).
struct AffineGrid {
    Eigen::MatrixXd px, py;
    AffineGrid(int nx, int ny) : px(ny, nx), py(ny, nx) {
        const double a = 40.0 * kPi / 180.0;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                px(j, i) = 1000.0 + 900.0 * std::cos(a) * i - 1100.0 * std::sin(a + 0.1) * j;
                py(j, i) = -500.0 + 900.0 * std::sin(a) * i + 1100.0 * std::cos(a + 0.1) * j;
            }
    }
};

/// u = 0.1 + 2e-5 x - 1e-5 y, v = -0.2 + 1e-5 x + 3e-5 y: linear in x, y, so linear in the
/// grid indices of an affine grid, which bilinear interpolation reproduces exactly.
double lin_u(double x, double y) { return 0.1 + 2e-5 * x - 1e-5 * y; }
double lin_v(double x, double y) { return -0.2 + 1e-5 * x + 3e-5 * y; }

CurvilinearCurrentField linear_field(const AffineGrid& g, OutOfDomain policy = OutOfDomain::Error) {
    Eigen::MatrixXd u(g.px.rows(), g.px.cols()), v(g.px.rows(), g.px.cols());
    for (Eigen::Index j = 0; j < u.rows(); ++j)
        for (Eigen::Index i = 0; i < u.cols(); ++i) {
            u(j, i) = lin_u(g.px(j, i), g.py(j, i));
            v(j, i) = lin_v(g.px(j, i), g.py(j, i));
        }
    return CurvilinearCurrentField(g.px, g.py, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), {u}, {v}, policy);
}
}  // namespace

TEST(Curvilinear, ReproducesALinearFieldOnAnAffineGrid) {
    const AffineGrid g(12, 9);
    const CurvilinearCurrentField f = linear_field(g);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ua(0.0, 11.0), ub(0.0, 8.0);
    for (int k = 0; k < 500; ++k) {
        const double gi = ua(rng), gj = ub(rng);
        // The point at grid position (gi, gj) of the affine map.
        const double a = 40.0 * kPi / 180.0;
        const double x = 1000.0 + 900.0 * std::cos(a) * gi - 1100.0 * std::sin(a + 0.1) * gj;
        const double y = -500.0 + 900.0 * std::sin(a) * gi + 1100.0 * std::cos(a + 0.1) * gj;
        const Velocity2 c = f.velocity(x, y, 0.0, 0.0);
        EXPECT_NEAR(c.x(), lin_u(x, y), 1e-12);
        EXPECT_NEAR(c.y(), lin_v(x, y), 1e-12);
        double fi = 0, fj = 0;
        ASSERT_TRUE(f.grid_position(x, y, fi, fj));
        EXPECT_NEAR(fi, gi, 1e-9);
        EXPECT_NEAR(fj, gj, 1e-9);
    }
}

TEST(Curvilinear, InvertsTheBilinearMapOfCurvedCells) {
    // A polar grid: node (i, j) at radius 5 km + 400 m * j, angle 0.05 rad * i. Points placed at
    // known fractions of a cell's bilinear map come back at those fractions.
    const int nx = 20, ny = 10;
    Eigen::MatrixXd px(ny, nx), py(ny, nx), u = Eigen::MatrixXd::Zero(ny, nx), v = u;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double r = 5000.0 + 400.0 * j, th = 0.05 * i;
            px(j, i) = r * std::cos(th);
            py(j, i) = r * std::sin(th);
            u(j, i) = i;  // the grid index itself: the lookup returns the fractional i
            v(j, i) = j;
        }
    const CurvilinearCurrentField f(px, py, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), {u}, {v});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 300; ++k) {
        const int i = static_cast<int>(unit(rng) * (nx - 1)), j = static_cast<int>(unit(rng) * (ny - 1));
        const double a = unit(rng), b = unit(rng);
        const double x = (1 - a) * (1 - b) * px(j, i) + a * (1 - b) * px(j, i + 1) + (1 - a) * b * px(j + 1, i) +
                         a * b * px(j + 1, i + 1);
        const double y = (1 - a) * (1 - b) * py(j, i) + a * (1 - b) * py(j, i + 1) + (1 - a) * b * py(j + 1, i) +
                         a * b * py(j + 1, i + 1);
        const Velocity2 c = f.velocity(x, y, 0.0, 0.0);
        EXPECT_NEAR(c.x(), i + a, 1e-9);
        EXPECT_NEAR(c.y(), j + b, 1e-9);
    }
}

TEST(Curvilinear, OutsideTheGridFollowsThePolicy) {
    const AffineGrid g(6, 5);
    const double x = -1e5, y = -1e5;
    EXPECT_THROW(linear_field(g, OutOfDomain::Error).velocity(x, y, 0, 0), DomainError);
    EXPECT_TRUE(std::isnan(linear_field(g, OutOfDomain::Error).sample(x, y, 0, 0).x()));
    EXPECT_TRUE(linear_field(g, OutOfDomain::Error).has_gaps());
    EXPECT_EQ(linear_field(g, OutOfDomain::Zero).velocity(x, y, 0, 0), Velocity2::Zero());
    // Clamp: just outside a corner node, the corner's value.
    const CurvilinearCurrentField clamp = linear_field(g, OutOfDomain::Clamp);
    const Velocity2 c = clamp.velocity(g.px(0, 0) - 50.0, g.py(0, 0) - 50.0, 0, 0);
    EXPECT_NEAR(c.x(), lin_u(g.px(0, 0), g.py(0, 0)), 1e-3);
    EXPECT_NEAR(c.y(), lin_v(g.px(0, 0), g.py(0, 0)), 1e-3);
}

TEST(Curvilinear, LandIsTheNearestNodeAndNeverLeaksIntoTheWater) {
    // A regular 1 km grid (as a curvilinear one) with land at node (i=3, j=3); water elsewhere,
    // u = 1 everywhere wet.
    const int n = 7;
    Eigen::MatrixXd px(n, n), py(n, n), u = Eigen::MatrixXd::Ones(n, n), v = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            px(j, i) = 1000.0 * i;
            py(j, i) = 1000.0 * j;
        }
    u(3, 3) = std::nan("");
    v(3, 3) = std::nan("");
    const CurvilinearCurrentField f(px, py, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), {u}, {v});
    // Inside the land node's own cell (within half a spacing in index space): land.
    EXPECT_TRUE(std::isnan(f.velocity(3000.0, 3000.0, 0, 0).x()));
    EXPECT_TRUE(std::isnan(f.velocity(3400.0, 2600.0, 0, 0).x()));
    // In a cell with the land corner but nearer a wet node: the wet corners' current, 1.
    EXPECT_DOUBLE_EQ(f.velocity(3600.0, 3000.0, 0, 0).x(), 1.0);
    EXPECT_DOUBLE_EQ(f.velocity(2400.0, 2400.0, 0, 0).x(), 1.0);
    // A cell whose four corners are wet is never land.
    EXPECT_DOUBLE_EQ(f.velocity(4500.0, 4500.0, 0, 0).x(), 1.0);
}

TEST(Curvilinear, TimesPastTheDataAreAnError) {
    const AffineGrid g(4, 4);
    Eigen::MatrixXd u = Eigen::MatrixXd::Constant(4, 4, 0.1), v = Eigen::MatrixXd::Zero(4, 4);
    const Eigen::VectorXd t = (Eigen::VectorXd(2) << 0.0, 3600.0).finished();
    const CurvilinearCurrentField f(g.px, g.py, Eigen::VectorXd::Zero(1), t, {u, 2 * u}, {v, v});
    const double x = g.px(1, 1), y = g.py(1, 1);
    EXPECT_NEAR(f.velocity(x, y, 0, 1800.0).x(), 0.15, 1e-12);
    try {
        f.velocity(x, y, 0, 7200.0);
        FAIL() << "no DomainError";
    } catch (const DomainError& e) {
        EXPECT_NE(std::string(e.what()).find("times [0, 3600]"), std::string::npos) << e.what();
    }
    EXPECT_EQ(f.time_begin(), 0.0);
    EXPECT_EQ(f.time_end(), 3600.0);
    // A leg that starts past the data is refused before planning.
    LocalPathOptions o;
    o.problem.cost.start_time = 5000.0;
    EXPECT_THROW(plan_local_path(Eigen::Vector3d(x, y, 5), Eigen::Vector3d(g.px(2, 2), g.py(2, 2), 5), f,
                                 Vehicle::paper(), o),
                 DomainError);
}

TEST(Curvilinear, APathAcrossLandIsUnreachableAndSaysWhere) {
    // 10 km square, 500 m grid, a land block in the middle; still water around it.
    const int n = 21;
    Eigen::MatrixXd px(n, n), py(n, n), u = Eigen::MatrixXd::Zero(n, n), v = u;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            px(j, i) = 500.0 * i;
            py(j, i) = 500.0 * j;
            if (i >= 9 && i <= 11 && j >= 6 && j <= 14) u(j, i) = v(j, i) = std::nan("");
        }
    const CurvilinearCurrentField f(px, py, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), {u}, {v});
    Eigen::MatrixX3d straight(101, 3);
    for (int k = 0; k <= 100; ++k) straight.row(k) << 1000.0 + 80.0 * k, 5000.0, 10.0;
    const PathEvaluation e = evaluate_path(straight, f, Vehicle::unconstrained(2.0));
    EXPECT_FALSE(e.feasible);
    EXPECT_FALSE(std::isfinite(e.travel_time));
    ASSERT_TRUE(e.crosses_no_data());
    EXPECT_NEAR(e.no_data_at.x(), 4250.0, 80.0);  // land begins half a cell before node i = 9
    // The paper cost model forbids it too.
    PathCostOptions paper;
    paper.model = CostModel::Paper;
    EXPECT_FALSE(evaluate_path(straight, f, Vehicle::unconstrained(2.0), paper).feasible);
    // The planner goes around, and no sample of its path is on land.
    const LocalPath leg = plan_local_path(Eigen::Vector3d(1000, 5000, 10), Eigen::Vector3d(9000, 5000, 10), f,
                                          Vehicle::paper());
    if (leg.status == LocalPathStatus::Feasible) {
        for (Eigen::Index k = 0; k < leg.points.rows(); ++k)
            EXPECT_TRUE(f.sample(leg.points(k, 0), leg.points(k, 1), 10.0, 0.0).allFinite()) << k;
    } else {
        EXPECT_NE(leg.message.find("crosses land or has no data at"), std::string::npos) << leg.message;
    }
}

TEST(Curvilinear, AMissionLongerThanTheDataIsRefusedUnlessClamped) {
    const AffineGrid g(6, 6);
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(6, 6), v = u;
    const Eigen::VectorXd t = (Eigen::VectorXd(2) << 0.0, 3600.0).finished();
    Eigen::MatrixX3d pos(3, 3);
    pos << g.px(1, 1), g.py(1, 1), 5, g.px(2, 3), g.py(2, 3), 5, g.px(4, 4), g.py(4, 4), 5;
    Eigen::MatrixX2i edges(3, 2);
    edges << 0, 1, 1, 2, 0, 2;
    const OperatingGraph graph(pos, edges);
    const CurvilinearCurrentField strict(g.px, g.py, Eigen::VectorXd::Zero(1), t, {u, u}, {v, v}, OutOfDomain::Error);
    EXPECT_THROW(MissionSupervisor(graph, strict, Vehicle::paper(), 7200.0, 0, 2), DomainError);
    const CurvilinearCurrentField clamp(g.px, g.py, Eigen::VectorXd::Zero(1), t, {u, u}, {v, v}, OutOfDomain::Clamp);
    MissionSupervisor supervisor(graph, clamp, Vehicle::paper(), 7200.0, 0, 2);
    EXPECT_TRUE(supervisor.report().warnings.empty());
    supervisor.plan_next_leg();
    supervisor.report_leg(4000.0);  // the first leg ends past the data's last time
    ASSERT_EQ(supervisor.report().warnings.size(), 1u);
    EXPECT_NE(supervisor.report().warnings[0].find("data end at t = 3600"), std::string::npos);
}
