// The control-point problem of one leg: frame, window, clipping, seeding helpers, evaluation.
#include <auvplan/path_problem.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace auvplan;

namespace {
const UniformCurrentField kStill(0.0, 0.0);
const Vehicle kFree = Vehicle::unconstrained(1.0);
}  // namespace

TEST(PathProblem, WindowScalesWithTheLegAndTheFrameFollowsIt) {
    for (double scale : {1.0, 1000.0}) {
        const Eigen::Vector3d a(100, 200, 5), b = a + scale * Eigen::Vector3d(3, 4, 0);
        const LocalPathProblem p(a, b, kStill, kFree);
        EXPECT_DOUBLE_EQ(p.leg_length(), 5 * scale);
        EXPECT_EQ(p.dimension(), 2 * p.options().control_points);
        EXPECT_NEAR(p.lower_bounds()(0), -0.35 * 5 * scale, 1e-9 * scale);
        EXPECT_NEAR(p.upper_bounds()(0), 1.35 * 5 * scale, 1e-9 * scale);
        EXPECT_NEAR(p.upper_bounds()(1), 0.6 * 5 * scale, 1e-9 * scale);
        // Along-track 5·scale from the start is the goal; cross-track is to the left.
        EXPECT_LT((p.to_world(5 * scale, 0, 0).head<2>() - b.head<2>()).norm(), 1e-9 * scale);
        const Eigen::Vector3d left = p.to_world(0, scale, 0);
        EXPECT_NEAR(left.x(), a.x() - 0.8 * scale, 1e-9 * scale);
        EXPECT_NEAR(left.y(), a.y() + 0.6 * scale, 1e-9 * scale);
    }
}

TEST(PathProblem, StraightSeedIsTheStraightLeg) {
    const Eigen::Vector3d a(0, 0, 10), b(30, -40, 50);
    const LocalPathProblem p(a, b, kStill, kFree);
    const Eigen::MatrixX3d path = p.path(p.straight(), 51);
    for (Eigen::Index k = 0; k < path.rows(); ++k) {
        const Eigen::Vector3d q = path.row(k).transpose();
        const double f = (q - a).dot(b - a) / (b - a).squaredNorm();
        EXPECT_LT((a + f * (b - a) - q).norm(), 1e-9);
    }
    const PathCost c = p.evaluate_cost(p.straight());
    EXPECT_NEAR(c.travel_time, (b - a).norm(), 1e-9);
    EXPECT_NEAR(p.evaluate(p.straight()).cost, (b - a).norm(), 1e-9);
}

TEST(PathProblem, FitRecoversAPathOfTheSameFamily) {
    const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0);
    const LocalPathProblem p(a, b, kStill, kFree);
    Eigen::VectorXd x = p.straight();
    for (int i = 0; i < p.options().control_points; ++i) x(2 * i + 1) = 2.0 * std::sin(3.14159 * (i + 1) / 9.0);
    const Eigen::MatrixX3d curve = p.path(x, 400);
    const Eigen::VectorXd back = p.fit(curve);
    const Eigen::MatrixX3d again = p.path(back, 400);
    EXPECT_LT((again - curve).rowwise().norm().maxCoeff(), 0.05);
    EXPECT_NEAR(p.evaluate_cost(back).length, p.evaluate_cost(x).length, 0.01);
}

TEST(PathProblem, ControlPointsAreClippedToTheMap) {
    LocalPathProblemOptions o;
    o.map.y_min = -1.0;
    o.map.y_max = 1.0;
    const LocalPathProblem p({0, 0, 0}, {10, 0, 0}, kStill, kFree, o);
    const Eigen::VectorXd far = p.upper_bounds();  // every control point at the window's corner
    const Eigen::MatrixX3d cp = p.control_points(far);
    EXPECT_LE(cp.col(1).maxCoeff(), 1.0);
    EXPECT_LE(p.path(far, 200).col(1).maxCoeff(), 1.0 + 1e-12);  // convex hull: the path too
}

TEST(PathProblem, CoincidentControlPointsDoNotBreakTheEvaluation) {
    const LocalPathProblem p({0, 0, 0}, {10, 0, 0}, kStill, kFree);
    const Eigen::VectorXd at_start = Eigen::VectorXd::Zero(p.dimension());  // all interior points on the start
    Evaluation e;
    ASSERT_NO_THROW(e = p.evaluate(at_start));
    EXPECT_NEAR(e.cost, 10.0, 1e-9);
}

TEST(PathProblem, RejectsBadInput) {
    EXPECT_THROW(LocalPathProblem({0, 0, 0}, {0, 0, 0}, kStill, kFree), std::invalid_argument);
    LocalPathProblemOptions o;
    o.degree = o.control_points + 2;  // needs control_points + 2 >= degree + 1
    EXPECT_THROW(LocalPathProblem({0, 0, 0}, {1, 0, 0}, kStill, kFree, o), std::invalid_argument);
    const LocalPathProblem p({0, 0, 0}, {1, 0, 0}, kStill, kFree);
    EXPECT_THROW(p.control_points(Eigen::VectorXd::Zero(3)), std::invalid_argument);
    EXPECT_THROW(p.fit(Eigen::MatrixX3d::Zero(1, 3)), std::invalid_argument);
    // A vertical leg has a window too.
    const LocalPathProblem vertical({0, 0, 0}, {0, 0, 10}, kStill, kFree);
    EXPECT_DOUBLE_EQ(vertical.leg_length(), 10.0);
    EXPECT_NEAR(vertical.evaluate_cost(vertical.straight()).travel_time, 10.0, 1e-9);
}
