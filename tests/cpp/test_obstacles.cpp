#include <auvplan/bathymetry.hpp>
#include <auvplan/local_planner.hpp>
#include <auvplan/obstacles.hpp>
#include <auvplan/reference_planner.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

using namespace auvplan;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Even-odd point in polygon by a ray to +x over every edge: the independent reference.
bool brute_inside(const std::vector<Eigen::MatrixX2d>& rings, double x, double y) {
    bool inside = false;
    for (const auto& r : rings)
        for (Eigen::Index k = 0, n = r.rows(); k < n; ++k) {
            const double x0 = r(k, 0), y0 = r(k, 1), x1 = r((k + 1) % n, 0), y1 = r((k + 1) % n, 1);
            if ((y0 > y) != (y1 > y) && x < x0 + (y - y0) / (y1 - y0) * (x1 - x0)) inside = !inside;
        }
    return inside;
}

Eigen::MatrixX2d circle(double cx, double cy, double r, int n) {
    Eigen::MatrixX2d p(n, 2);
    for (int k = 0; k < n; ++k) p.row(k) << cx + r * std::cos(2 * kPi * k / n), cy + r * std::sin(2 * kPi * k / n);
    return p;
}

/// A seven-pointed star of 300 vertices (radius 600-1400 m) with a round hole of 300 m.
std::vector<Eigen::MatrixX2d> star_with_a_hole() {
    const int n = 300;
    Eigen::MatrixX2d star(n, 2);
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n, r = 1000.0 * (1.0 + 0.4 * std::sin(7 * a));
        star.row(k) << r * std::cos(a), r * std::sin(a);
    }
    return {star, circle(100.0, -50.0, 300.0, 40)};
}

std::shared_ptr<ObstructedField> obstructed(std::shared_ptr<const CurrentField> f, std::vector<NoGoZone> zones) {
    return std::make_shared<ObstructedField>(std::move(f), std::make_shared<Obstacles>(std::move(zones)));
}

int blocked_samples(const Obstacles& o, const Eigen::MatrixX3d& p) {
    int n = 0;
    for (Eigen::Index k = 0; k < p.rows(); ++k) n += o.blocked(p.row(k).transpose());
    for (Eigen::Index k = 0; k + 1 < p.rows(); ++k) n += o.segment_blocked(p.row(k).transpose(), p.row(k + 1).transpose());
    return n;
}
}  // namespace

TEST(Obstacles, PointsInsideAStarWithAHoleAgreeWithBruteForce) {
    const std::vector<Eigen::MatrixX2d> rings = star_with_a_hole();
    const Obstacles o({NoGoZone{rings, -INFINITY, INFINITY, "star"}});
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1500.0, 1500.0);
    for (int k = 0; k < 20000; ++k) {
        const double x = u(rng), y = u(rng);
        ASSERT_EQ(o.blocked({x, y, 5.0}), brute_inside(rings, x, y)) << x << ", " << y;
    }
    EXPECT_NE(o.reason({0.0, 500.0, 5.0}).find("'star'"), std::string::npos);
    EXPECT_EQ(o.reason({100.0, -50.0, 5.0}), "");  // in the hole
}

TEST(Obstacles, RegionsCalledClearHoldNoForbiddenPoint) {
    // region_clear may say "not sure" (false) but never "clear" for a box that meets a zone:
    // checked on a dense lattice of points in each box and on the box's edges, against the
    // brute-force test; the depth range and the seabed are honoured too.
    const std::vector<Eigen::MatrixX2d> rings = star_with_a_hole();
    const Obstacles o({NoGoZone{rings, 0.0, 50.0, "star"}});
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-2000.0, 2000.0), w(1.0, 600.0);
    int clear = 0;
    for (int k = 0; k < 3000; ++k) {
        const Eigen::Vector2d lo(u(rng), u(rng)), hi = lo + Eigen::Vector2d(w(rng), w(rng));
        if (!o.region_clear(lo, hi, 10.0, 20.0)) continue;
        ++clear;
        for (int i = 0; i <= 20; ++i)
            for (int j = 0; j <= 20; ++j) {
                const double x = lo.x() + (hi.x() - lo.x()) * i / 20.0, y = lo.y() + (hi.y() - lo.y()) * j / 20.0;
                ASSERT_FALSE(brute_inside(rings, x, y)) << "box " << lo.transpose() << " .. " << hi.transpose();
            }
        ASSERT_FALSE(o.segment_blocked({lo.x(), lo.y(), 15.0}, {hi.x(), lo.y(), 15.0}));
        ASSERT_FALSE(o.segment_blocked({lo.x(), hi.y(), 15.0}, {hi.x(), hi.y(), 15.0}));
    }
    EXPECT_GT(clear, 1000);  // and it is not uselessly timid: most boxes away from the star pass
    // The hole of the star is open water; below the zone's depth range everything is clear.
    EXPECT_TRUE(o.region_clear({60.0, -90.0}, {140.0, -10.0}, 10.0, 20.0));
    EXPECT_TRUE(o.region_clear({-500.0, -500.0}, {500.0, 500.0}, 60.0, 80.0));
    EXPECT_FALSE(o.region_clear({-500.0, -500.0}, {500.0, 500.0}, 40.0, 80.0));
    // A depth limit, and a seabed (not located by the test: never called clear).
    const Obstacles deep({}, nullptr, 0.0, 100.0);
    EXPECT_TRUE(deep.region_clear({0.0, 0.0}, {1.0, 1.0}, 10.0, 90.0));
    EXPECT_FALSE(deep.region_clear({0.0, 0.0}, {1.0, 1.0}, 10.0, 110.0));
    const auto seabed = std::make_shared<Bathymetry>(Bathymetry::regular(Eigen::Vector2d(0, 10), Eigen::Vector2d(0, 10),
                                                                         Eigen::Matrix2d::Constant(500.0)));
    EXPECT_FALSE(Obstacles({}, seabed, 5.0).region_clear({1.0, 1.0}, {2.0, 2.0}, 10.0, 10.0));
}

TEST(Obstacles, SegmentsCrossingAThinWallBetweenTheirEndsAreBlocked) {
    Eigen::MatrixX2d wall(4, 2);
    wall << -1.0, -500.0, 1.0, -500.0, 1.0, 500.0, -1.0, 500.0;  // 2 m thick
    const Obstacles o({NoGoZone{{wall}, -INFINITY, INFINITY, "wall"}});
    EXPECT_FALSE(o.blocked({-100.0, 0.0, 5.0}));
    EXPECT_FALSE(o.blocked({100.0, 0.0, 5.0}));
    EXPECT_TRUE(o.segment_blocked({-100.0, 0.0, 5.0}, {100.0, 0.0, 5.0}));
    EXPECT_FALSE(o.segment_blocked({-100.0, 600.0, 5.0}, {100.0, 600.0, 5.0}));   // past its end
    EXPECT_TRUE(o.segment_blocked({-100.0, 400.0, 5.0}, {100.0, 600.0, 5.0}));    // clips its corner
}

TEST(Obstacles, ZonesHoldOnlyBetweenTheirDepths) {
    const Obstacles o({NoGoZone{{circle(0, 0, 500, 32)}, 0.0, 20.0, "shipping lane"}});
    EXPECT_TRUE(o.blocked({0.0, 0.0, 10.0}));
    EXPECT_FALSE(o.blocked({0.0, 0.0, 30.0}));
    EXPECT_FALSE(o.segment_blocked({-800.0, 0.0, 30.0}, {800.0, 0.0, 30.0}));   // under it
    EXPECT_TRUE(o.segment_blocked({-800.0, 0.0, 30.0}, {800.0, 0.0, 5.0}));     // rising into it
    EXPECT_FALSE(o.segment_blocked({-800.0, 0.0, 100.0}, {0.0, 0.0, 30.0}));     // stays below 20 m
}

TEST(Obstacles, TheSeabedWithAMinimumAltitudeAndAMaximumDepth) {
    // A seabed sloping from 20 m at x = 0 to 120 m at x = 1000.
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(11, 0.0, 1000.0), y = Eigen::VectorXd::LinSpaced(3, -500.0, 500.0);
    Eigen::MatrixXd d(3, 11);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 11; ++i) d(j, i) = 20.0 + 100.0 * x(i) / 1000.0;
    auto bathy = std::make_shared<Bathymetry>(Bathymetry::regular(x, y, d));
    EXPECT_NEAR(bathy->depth(250.0, 0.0), 45.0, 1e-9);
    const Obstacles o({}, bathy, 5.0, 80.0);
    EXPECT_FALSE(o.blocked({500.0, 0.0, 64.0}));  // seabed 70, 6 m above it
    EXPECT_TRUE(o.blocked({500.0, 0.0, 66.0}));
    EXPECT_NE(o.reason({500.0, 0.0, 66.0}).find("above the seabed"), std::string::npos);
    EXPECT_TRUE(o.blocked({900.0, 0.0, 90.0}));  // deeper than the 80 m limit
    EXPECT_TRUE(o.blocked({-10.0, 0.0, 5.0}));   // off the bathymetry: unknown
    // A level segment at 30 m from deep to shallow water meets the rising seabed half-way.
    EXPECT_TRUE(o.segment_blocked({900.0, 0.0, 30.0}, {100.0, 0.0, 30.0}));
    EXPECT_FALSE(o.segment_blocked({900.0, 0.0, 30.0}, {200.0, 0.0, 30.0}));  // seabed 40 there: 10 m above
}

TEST(ObstacleLegs, AroundADiscInStillWaterIsTheTangentArcTangentPath) {
    // Start and goal 3 km either side of a 1 km disc (a circumscribed 128-gon): the shortest path
    // is two tangents and the arc between them.
    const double R = 1000.0, d = 3000.0;
    const auto field = obstructed(std::make_shared<UniformCurrentField>(0.0, 0.0),
                                  {NoGoZone{{circle(0, 0, R / std::cos(kPi / 128), 128)}, -INFINITY, INFINITY, "island"}});
    const Vehicle v = Vehicle::paper();
    const LocalPath leg = plan_local_path({-d, 0, 10}, {d, 0, 10}, *field, v);
    ASSERT_EQ(leg.status, LocalPathStatus::Feasible) << leg.message;
    const double L = 2 * std::sqrt(d * d - R * R) + R * (kPi - 2 * std::acos(R / d));
    EXPECT_GT(leg.length, L);
    EXPECT_LT(leg.travel_time, 1.01 * L / v.speed);
    EXPECT_EQ(blocked_samples(*field->obstacles(), leg.points), 0);
}

TEST(ObstacleLegs, AWallWithAGap) {
    Eigen::MatrixX2d lo(4, 2), hi(4, 2);
    lo << -50, -5000, 50, -5000, 50, 1500, -50, 1500;
    hi << -50, 1900, 50, 1900, 50, 5000, -50, 5000;
    const auto field = obstructed(std::make_shared<UniformCurrentField>(0.0, 0.0),
                                  {NoGoZone{{lo}, -INFINITY, INFINITY, "south"}, NoGoZone{{hi}, -INFINITY, INFINITY, "north"}});
    const Vehicle v = Vehicle::paper();
    const LocalPath leg = plan_local_path({-3000, 0, 10}, {3000, 0, 10}, *field, v);
    ASSERT_EQ(leg.status, LocalPathStatus::Feasible) << leg.message;
    // Through the gap, round its lower corners: two slanted runs and the wall's thickness.
    const double L = 2 * std::hypot(2950.0, 1500.0) + 100.0;
    EXPECT_GT(leg.length, L - 1.0);
    EXPECT_LT(leg.travel_time, 1.01 * L / v.speed);
    EXPECT_EQ(blocked_samples(*field->obstacles(), leg.points), 0);
}

TEST(ObstacleLegs, AUniformCurrentPastADiscMatchesAFineLattice) {
    const auto field = obstructed(std::make_shared<UniformCurrentField>(0.8, 0.3),
                                  {NoGoZone{{circle(0, 0, 1000.0, 96)}, -INFINITY, INFINITY, "island"}});
    const Vehicle v = Vehicle::paper();
    const LocalPath leg = plan_local_path({-3000, -200, 10}, {3000, 300, 10}, *field, v);
    ASSERT_EQ(leg.status, LocalPathStatus::Feasible) << leg.message;
    ReferencePlannerOptions fine;
    fine.grid_cells = 400;
    fine.stencil_radius = 6;
    const ReferencePath ref = plan_reference_path({-3000, -200, 10}, {3000, 300, 10}, *field, v.speed, fine);
    ASSERT_TRUE(ref.reachable);
    EXPECT_LT(leg.travel_time, 1.01 * ref.travel_time);
    EXPECT_EQ(blocked_samples(*field->obstacles(), leg.points), 0);
}
