#pragma once
// Clamped B-spline curves in 3D: the shape of a local path between two route nodes.
#include <vector>

#include <Eigen/Core>

namespace auvplan {

/// A clamped B-spline C(u), u in [0, 1], with a uniform interior knot vector. Clamping makes the
/// curve start exactly at the first control point and end exactly at the last, tangent to the
/// control polygon there.
class BSpline {
public:
    /// control_points (n,3) with n >= degree + 1; degree >= 1 (cubic by default).
    explicit BSpline(Eigen::MatrixX3d control_points, int degree = 3);

    int degree() const { return degree_; }
    const Eigen::MatrixX3d& control_points() const { return control_; }
    const std::vector<double>& knots() const { return knots_; }

    /// C(u); u outside [0, 1] is an error.
    Eigen::Vector3d evaluate(double u) const;
    /// d^order C / du^order (order >= 0); zero beyond the degree.
    Eigen::Vector3d derivative(double u, int order = 1) const;
    /// The spline of the derivative, degree - 1 (its knots lose one at each end).
    BSpline derivative_spline() const;

    /// m >= 2 points at parameters evenly spaced in [0, 1].
    Eigen::MatrixX3d sample(int m) const;
    /// m >= 2 points evenly spaced in arc length (first and last are the end points).
    Eigen::MatrixX3d sample_arc_length(int m) const;
    /// The (m, n) matrix of the n basis functions at parameters u (m,), u in [0, 1]: the samples
    /// at u are basis_matrix(u) * control_points(). Rows sum to 1. With it a fixed sampling of a
    /// spline whose control points change is one matrix product.
    Eigen::MatrixXd basis_matrix(const Eigen::VectorXd& u) const;
    /// Total arc length (Gauss-Legendre on each knot span).
    double length() const;
    /// Arc length from 0 to u.
    double length(double u) const;

private:
    BSpline(Eigen::MatrixX3d control_points, int degree, std::vector<double> knots);
    int find_span(double u) const;
    static double span_length(const BSpline& derivative, double a, double b);

    Eigen::MatrixX3d control_;
    int degree_;
    std::vector<double> knots_;
};

}  // namespace auvplan
