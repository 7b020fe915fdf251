#include <auvplan/bspline.hpp>
#include <gtest/gtest.h>

#include <cmath>

using auvplan::BSpline;

namespace {
Eigen::MatrixX3d wiggle() {
    Eigen::MatrixX3d c(6, 3);
    c << 0, 0, 0, 10, 5, 1, 20, -5, 2, 30, 8, 3, 40, 0, 1, 50, 3, 0;
    return c;
}
}  // namespace

TEST(BSpline, EndpointsExact) {
    for (int degree : {1, 2, 3, 5}) {
        const BSpline s(wiggle(), degree);
        EXPECT_EQ(s.evaluate(0.0), wiggle().row(0).transpose());
        EXPECT_EQ(s.evaluate(1.0), wiggle().row(5).transpose());
        EXPECT_EQ(s.sample(7).row(6), wiggle().row(5));
    }
}

TEST(BSpline, CollinearControlPointsGiveAStraightLine) {
    // Evenly spaced collinear control points reproduce the line (linear precision).
    Eigen::MatrixX3d c(5, 3);
    for (int i = 0; i < 5; ++i) c.row(i) << 2.0 * i, -1.0 * i, 0.5 * i;
    const BSpline s(c);
    EXPECT_NEAR(s.length(), c.row(4).norm(), 1e-10);
    const Eigen::MatrixX3d pts = s.sample_arc_length(11);
    for (int k = 0; k < 11; ++k) EXPECT_NEAR((pts.row(k) - c.row(4) * (k / 10.0)).norm(), 0.0, 1e-9);
}

TEST(BSpline, DerivativeMatchesFiniteDifferences) {
    const BSpline s(wiggle());
    for (double u : {0.1, 0.33, 0.5, 0.77, 0.9}) {
        const double h = 1e-6;
        const Eigen::Vector3d fd = (s.evaluate(u + h) - s.evaluate(u - h)) / (2 * h);
        EXPECT_NEAR((s.derivative(u) - fd).norm(), 0.0, 1e-5);
        const Eigen::Vector3d fd2 = (s.derivative(u + h) - s.derivative(u - h)) / (2 * h);
        EXPECT_NEAR((s.derivative(u, 2) - fd2).norm(), 0.0, 1e-3);
    }
    EXPECT_EQ(s.derivative(0.5, 4), Eigen::Vector3d::Zero());
    EXPECT_EQ(s.derivative(0.5, 0), s.evaluate(0.5));
}

TEST(BSpline, ClampedEndTangentsFollowTheControlPolygon) {
    // Clamped cubic on uniform knots: C'(0) = p/(u_{p+1}) (P1 - P0), with u_{p+1} = 1/(n-p).
    const BSpline s(wiggle());
    const Eigen::Vector3d expected = 3.0 * 3.0 * (wiggle().row(1) - wiggle().row(0)).transpose();
    EXPECT_NEAR((s.derivative(0.0) - expected).norm(), 0.0, 1e-9);
}

TEST(BSpline, ArcLengthSamplingIsEven) {
    const BSpline s(wiggle());
    const Eigen::MatrixX3d pts = s.sample_arc_length(50);
    const double total = s.length();
    // Chords of an even arc-length sampling are nearly equal to total / 49.
    for (int k = 0; k + 1 < 50; ++k) EXPECT_NEAR((pts.row(k + 1) - pts.row(k)).norm(), total / 49, 0.02 * total / 49);
    // And the length agrees with a dense polyline.
    const Eigen::MatrixX3d dense = s.sample(20001);
    double poly = 0;
    for (int k = 0; k + 1 < dense.rows(); ++k) poly += (dense.row(k + 1) - dense.row(k)).norm();
    EXPECT_NEAR(total, poly, 1e-6 * total);
}

TEST(BSpline, RejectsBadInput) {
    EXPECT_THROW(BSpline(wiggle().topRows(3), 3), std::invalid_argument);
    EXPECT_THROW(BSpline(wiggle(), 0), std::invalid_argument);
    EXPECT_THROW(BSpline(wiggle()).evaluate(1.5), std::invalid_argument);
    EXPECT_THROW(BSpline(wiggle()).sample(1), std::invalid_argument);
}

TEST(BSpline, BasisMatrixReproducesTheCurve) {
    Eigen::MatrixX3d cp(7, 3);
    cp << 0, 0, 0, 1, 2, 0, 3, -1, 1, 4, 4, 2, 6, 1, 0, 7, 3, 1, 9, 0, 0;
    for (int degree : {1, 2, 3, 5}) {
        const BSpline s(cp, degree);
        const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(23, 0.0, 1.0);
        const Eigen::MatrixXd b = s.basis_matrix(u);
        ASSERT_EQ(b.rows(), 23);
        ASSERT_EQ(b.cols(), 7);
        EXPECT_TRUE((b.array() >= -1e-15).all());
        for (Eigen::Index r = 0; r < b.rows(); ++r) {
            EXPECT_NEAR(b.row(r).sum(), 1.0, 1e-14);  // partition of unity
            EXPECT_LT((b.row(r) * cp - s.evaluate(u(r)).transpose()).norm(), 1e-12) << "degree " << degree;
        }
    }
    EXPECT_THROW(BSpline(cp).basis_matrix(Eigen::VectorXd::Constant(1, 1.5)), std::invalid_argument);
}
