#include "auvplan/bspline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "auvplan/detail/check.hpp"

namespace auvplan {

namespace {
// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussX = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                           0.9061798459386640};
constexpr std::array<double, 5> kGaussW = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                           0.2369268850561891, 0.2369268850561891};

void check_parameter(double u) {
    if (!(u >= 0.0 && u <= 1.0)) detail::fail_argument("u", u, "spline parameter must lie in [0, 1]");
}
}  // namespace

BSpline::BSpline(Eigen::MatrixX3d control_points, int degree) : control_(std::move(control_points)), degree_(degree) {
    if (degree_ < 1) detail::fail_argument("degree", degree_, "must be at least 1");
    const auto n = control_.rows();
    if (n < degree_ + 1)
        detail::fail_argument("control_points.shape[0]", n,
                              "needs at least degree + 1 = " + std::to_string(degree_ + 1) + " control points");
    if (!control_.allFinite()) detail::fail_argument("control_points", "non-finite entry", "must be finite");
    // Clamped uniform knots: degree+1 zeros, n-degree-1 evenly spaced interior knots, degree+1 ones.
    const auto spans = static_cast<int>(n) - degree_;
    knots_.assign(static_cast<std::size_t>(n + degree_ + 1), 0.0);
    for (int i = 0; i <= spans; ++i) knots_[static_cast<std::size_t>(degree_ + i)] = static_cast<double>(i) / spans;
    for (std::size_t i = static_cast<std::size_t>(n); i < knots_.size(); ++i) knots_[i] = 1.0;
}

BSpline::BSpline(Eigen::MatrixX3d control_points, int degree, std::vector<double> knots)
    : control_(std::move(control_points)), degree_(degree), knots_(std::move(knots)) {}

int BSpline::find_span(double u) const {
    // Largest i with knots[i] <= u < knots[i+1], restricted to [degree, n-1] so that u = 1
    // falls in the last non-empty span.
    const int n = static_cast<int>(control_.rows());
    const auto it = std::upper_bound(knots_.begin() + degree_, knots_.begin() + n, u);
    return std::clamp(static_cast<int>(it - knots_.begin()) - 1, degree_, n - 1);
}

Eigen::Vector3d BSpline::evaluate(double u) const {
    check_parameter(u);
    // de Boor's algorithm on the degree+1 control points that act on the span.
    const int k = find_span(u);
    const int p = degree_;
    std::vector<Eigen::Vector3d> d(static_cast<std::size_t>(p + 1));
    for (int j = 0; j <= p; ++j) d[static_cast<std::size_t>(j)] = control_.row(j + k - p).transpose();
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const double left = knots_[static_cast<std::size_t>(j + k - p)];
            const double right = knots_[static_cast<std::size_t>(j + 1 + k - r)];
            const double alpha = right > left ? (u - left) / (right - left) : 0.0;
            d[static_cast<std::size_t>(j)] =
                (1.0 - alpha) * d[static_cast<std::size_t>(j - 1)] + alpha * d[static_cast<std::size_t>(j)];
        }
    return d[static_cast<std::size_t>(p)];
}

Eigen::MatrixXd BSpline::basis_matrix(const Eigen::VectorXd& u) const {
    const int p = degree_;
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(u.size(), control_.rows());
    std::vector<double> basis(static_cast<std::size_t>(p + 1)), left(basis.size()), right(basis.size());
    for (Eigen::Index row = 0; row < u.size(); ++row) {
        check_parameter(u(row));
        // The p + 1 non-zero basis functions on the span (Piegl & Tiller, algorithm A2.2).
        const int k = find_span(u(row));
        basis[0] = 1.0;
        for (int j = 1; j <= p; ++j) {
            left[static_cast<std::size_t>(j)] = u(row) - knots_[static_cast<std::size_t>(k + 1 - j)];
            right[static_cast<std::size_t>(j)] = knots_[static_cast<std::size_t>(k + j)] - u(row);
            double saved = 0.0;
            for (int r = 0; r < j; ++r) {
                const double denom = right[static_cast<std::size_t>(r + 1)] + left[static_cast<std::size_t>(j - r)];
                const double temp = denom != 0.0 ? basis[static_cast<std::size_t>(r)] / denom : 0.0;
                basis[static_cast<std::size_t>(r)] = saved + right[static_cast<std::size_t>(r + 1)] * temp;
                saved = left[static_cast<std::size_t>(j - r)] * temp;
            }
            basis[static_cast<std::size_t>(j)] = saved;
        }
        for (int j = 0; j <= p; ++j) out(row, k - p + j) = basis[static_cast<std::size_t>(j)];
    }
    return out;
}

BSpline BSpline::derivative_spline() const {
    const auto n = control_.rows();
    const int p = degree_;
    if (p == 0) detail::fail_argument("degree", p, "a degree-0 spline has no derivative spline");
    Eigen::MatrixX3d q(n - 1, 3);
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        const double du = knots_[static_cast<std::size_t>(i + p + 1)] - knots_[static_cast<std::size_t>(i + 1)];
        q.row(i) = du > 0.0 ? Eigen::RowVector3d((p / du) * (control_.row(i + 1) - control_.row(i)))
                            : Eigen::RowVector3d::Zero();
    }
    return BSpline(q, p - 1, std::vector<double>(knots_.begin() + 1, knots_.end() - 1));
}

Eigen::Vector3d BSpline::derivative(double u, int order) const {
    check_parameter(u);
    if (order < 0) detail::fail_argument("order", order, "must be non-negative");
    if (order > degree_) return Eigen::Vector3d::Zero();
    if (order == 0) return evaluate(u);
    BSpline d = derivative_spline();
    for (int i = 1; i < order; ++i) d = d.derivative_spline();
    return d.evaluate(u);
}

Eigen::MatrixX3d BSpline::sample(int m) const {
    if (m < 2) detail::fail_argument("m", m, "needs at least 2 samples");
    Eigen::MatrixX3d out(m, 3);
    for (int i = 0; i < m; ++i) out.row(i) = evaluate(static_cast<double>(i) / (m - 1)).transpose();
    out.row(m - 1) = control_.row(control_.rows() - 1);  // exact end point, free of round-off
    out.row(0) = control_.row(0);
    return out;
}

double BSpline::span_length(const BSpline& d, double a, double b) {
    auto speed = [&](double u) { return d.evaluate(u).norm(); };
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double s = 0.0;
    for (std::size_t g = 0; g < kGaussX.size(); ++g) s += kGaussW[g] * speed(mid + half * kGaussX[g]);
    return s * half;
}

double BSpline::length(double u) const {
    check_parameter(u);
    // Integrate each knot span in 4 pieces: the integrand |C'| is smooth inside a span.
    const BSpline d = derivative_spline();
    double total = 0.0;
    for (std::size_t i = static_cast<std::size_t>(degree_); i + 1 < knots_.size() - static_cast<std::size_t>(degree_); ++i) {
        const double a = knots_[i], b = std::min(knots_[i + 1], u);
        if (b <= a) continue;
        for (int piece = 0; piece < 4; ++piece)
            total += span_length(d, a + (b - a) * piece / 4.0, a + (b - a) * (piece + 1) / 4.0);
        if (knots_[i + 1] >= u) break;
    }
    return total;
}

double BSpline::length() const { return length(1.0); }

Eigen::MatrixX3d BSpline::sample_arc_length(int m) const {
    if (m < 2) detail::fail_argument("m", m, "needs at least 2 samples");
    // A table of arc length against parameter, then Newton on s(u) = target from the table's
    // linear estimate; |C'(u)| is ds/du.
    const BSpline d = derivative_spline();
    const int table_size = 8 * static_cast<int>(control_.rows()) + 1;  // Newton refines between entries
    std::vector<double> us(static_cast<std::size_t>(table_size)), ss(static_cast<std::size_t>(table_size));
    us[0] = 0.0;
    ss[0] = 0.0;
    for (int i = 1; i < table_size; ++i) {
        us[static_cast<std::size_t>(i)] = static_cast<double>(i) / (table_size - 1);
        ss[static_cast<std::size_t>(i)] =
            ss[static_cast<std::size_t>(i - 1)] + span_length(d, us[static_cast<std::size_t>(i - 1)], us[static_cast<std::size_t>(i)]);
    }
    const double total = ss.back();
    Eigen::MatrixX3d out(m, 3);
    out.row(0) = control_.row(0);
    out.row(m - 1) = control_.row(control_.rows() - 1);
    for (int k = 1; k + 1 < m; ++k) {
        const double target = total * k / (m - 1);
        const auto it = std::upper_bound(ss.begin(), ss.end(), target);
        const auto j = static_cast<std::size_t>(std::clamp<long>(it - ss.begin(), 1, table_size - 1));
        const double s0 = ss[j - 1], s1 = ss[j];
        double u = s1 > s0 ? us[j - 1] + (us[j] - us[j - 1]) * (target - s0) / (s1 - s0) : us[j - 1];
        double s_at_u = s0 + span_length(d, us[j - 1], u);
        for (int it_newton = 0; it_newton < 3; ++it_newton) {
            const double speed = d.evaluate(u).norm();
            if (speed <= 0.0) break;
            const double next = std::clamp(u - (s_at_u - target) / speed, us[j - 1], us[j]);
            s_at_u = s0 + span_length(d, us[j - 1], next);
            u = next;
        }
        out.row(k) = evaluate(u).transpose();
    }
    return out;
}

}  // namespace auvplan
