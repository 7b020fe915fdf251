#include "auvplan/current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"
#include "auvplan/error.hpp"
#include "auvplan/units.hpp"

namespace auvplan {

// ---------------------------------------------------------------- CurrentField (batch forms)

namespace {
void check_points(const Eigen::Ref<const Eigen::MatrixXd>& points) {
    if (points.cols() != 2 && points.cols() != 3)
        detail::fail_argument("points.shape[1]", points.cols(), "points must be (m,2) or (m,3)");
}
}  // namespace

Eigen::MatrixX2d CurrentField::velocity(const Eigen::Ref<const Eigen::MatrixXd>& points, double t) const {
    check_points(points);
    Eigen::MatrixX2d out(points.rows(), 2);
    const bool has_z = points.cols() == 3;
    for (Eigen::Index k = 0; k < points.rows(); ++k)
        out.row(k) = velocity(points(k, 0), points(k, 1), has_z ? points(k, 2) : 0.0, t).transpose();
    return out;
}

Eigen::MatrixX2d CurrentField::velocity(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                        const Eigen::Ref<const Eigen::VectorXd>& times) const {
    check_points(points);
    if (times.size() != points.rows())
        detail::fail_argument("t.size", times.size(),
                              "must equal the number of points (" + std::to_string(points.rows()) + ")");
    Eigen::MatrixX2d out(points.rows(), 2);
    const bool has_z = points.cols() == 3;
    for (Eigen::Index k = 0; k < points.rows(); ++k)
        out.row(k) = velocity(points(k, 0), points(k, 1), has_z ? points(k, 2) : 0.0, times(k)).transpose();
    return out;
}

double CurrentField::time_begin() const { return -std::numeric_limits<double>::infinity(); }

double CurrentField::time_end() const { return std::numeric_limits<double>::infinity(); }

// ---------------------------------------------------------------- UniformCurrentField

UniformCurrentField::UniformCurrentField(double u, double v) : u_(u), v_(v) {
    detail::require_finite("u", u);
    detail::require_finite("v", v);
}

Velocity2 UniformCurrentField::velocity(double, double, double, double) const { return {u_, v_}; }

// ---------------------------------------------------------------- LambVortexField

void LambVortexOptions::validate() const {
    if (n_vortices < 1) detail::fail_argument("n_vortices", n_vortices, "must be at least 1");
    detail::require_positive("extent_x", extent_x);
    detail::require_positive("extent_y", extent_y);
    detail::require_positive("radius_min", radius_min);
    detail::require_positive("radius_max", radius_max);
    if (radius_max < radius_min)
        detail::fail_argument("radius_max", radius_max, "must be >= radius_min = " + detail::to_text(radius_min));
    detail::require_positive("vehicle_speed", vehicle_speed);
    detail::require_non_negative("peak_speed_ratio", peak_speed_ratio);
}

LambVortexField::LambVortexField(Eigen::MatrixX2d centers, Eigen::VectorXd radii, Eigen::VectorXd circulations)
    : centers_(std::move(centers)), radii_(std::move(radii)), circulations_(std::move(circulations)) {
    const Eigen::Index n = centers_.rows();
    if (radii_.size() != n)
        detail::fail_argument("radii.size", radii_.size(), "must equal centers rows (" + std::to_string(n) + ")");
    if (circulations_.size() != n)
        detail::fail_argument("circulations.size", circulations_.size(),
                              "must equal centers rows (" + std::to_string(n) + ")");
    if (!centers_.allFinite()) detail::fail_argument("centers", "non-finite entry", "must be finite");
    for (Eigen::Index i = 0; i < n; ++i) {
        detail::require_positive("radii[" + std::to_string(i) + "]", radii_(i));
        detail::require_finite("circulations[" + std::to_string(i) + "]", circulations_(i));
    }
}

Velocity2 LambVortexField::velocity(double x, double y, double, double) const {
    constexpr double kTwoPi = 2.0 * units::kPi;
    Velocity2 c = Velocity2::Zero();
    for (Eigen::Index i = 0; i < centers_.rows(); ++i) {
        const double dx = x - centers_(i, 0);
        const double dy = y - centers_(i, 1);
        const double r2 = dx * dx + dy * dy;
        const double rho2 = radii_(i) * radii_(i);
        // (1 - exp(-q)) / r² with q = r²/ρ²; expm1 keeps precision near the centre, where the
        // limit is 1/ρ², so the field is exactly 0 at the centre and smooth around it.
        const double q = r2 / rho2;
        const double shape = q > 1e-12 ? -std::expm1(-q) / r2 : 1.0 / rho2;
        const double k = circulations_(i) / kTwoPi * shape;
        c.x() -= k * dy;
        c.y() += k * dx;
    }
    return c;
}

double LambVortexField::peak_radius_ratio() {
    // Maximise g(q) = (1 - e^-q) / sqrt(q): g'(q) = 0  <=>  2 q e^-q = 1 - e^-q. Newton on
    // h(q) = 1 - e^-q - 2 q e^-q from q = 1.25 converges in a few steps (root q* ≈ 1.25643).
    double q = 1.25;
    for (int it = 0; it < 50; ++it) {
        const double e = std::exp(-q);
        const double h = 1.0 - e - 2.0 * q * e;
        const double dh = e - 2.0 * e + 2.0 * q * e;  // d/dq
        const double step = h / dh;
        q -= step;
        if (std::abs(step) < 1e-15) break;
    }
    return std::sqrt(q);
}

double LambVortexField::single_vortex_peak_speed(double radius, double circulation) {
    const double a = peak_radius_ratio();
    return std::abs(circulation) / (2.0 * units::kPi * a * radius) * (1.0 - std::exp(-a * a));
}

LambVortexField LambVortexField::random(const LambVortexOptions& options) {
    options.validate();
    detail::Rng rng(options.seed);
    const int n = options.n_vortices;
    Eigen::MatrixX2d centers(n, 2);
    Eigen::VectorXd radii(n), circulations(n);
    for (int i = 0; i < n; ++i) {
        centers(i, 0) = rng.uniform(0.0, options.extent_x);
        centers(i, 1) = rng.uniform(0.0, options.extent_y);
        radii(i) = rng.uniform(options.radius_min, options.radius_max);
        // Unit single-vortex peak, random sign and a strength spread of [0.5, 1]: the common
        // scale below then sets the field's peak.
        const double sign = rng.uniform01() < 0.5 ? -1.0 : 1.0;
        const double strength = rng.uniform(0.5, 1.0);
        circulations(i) = sign * strength / single_vortex_peak_speed(radii(i), 1.0);
    }
    LambVortexField unit(centers, radii, circulations);
    const int grid = 100;
    double peak = 0.0;
    for (int j = 0; j < grid; ++j)
        for (int i = 0; i < grid; ++i) {
            const double x = options.extent_x * i / (grid - 1);
            const double y = options.extent_y * j / (grid - 1);
            peak = std::max(peak, unit.velocity(x, y, 0.0, 0.0).norm());
        }
    const double target = options.peak_speed_ratio * options.vehicle_speed;
    const double scale = peak > 0.0 ? target / peak : 0.0;
    return LambVortexField(centers, radii, circulations * scale);
}

// ---------------------------------------------------------------- GridCurrentField

GridCurrentField::GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::MatrixXd u, Eigen::MatrixXd v,
                                   OutOfDomain policy)
    : GridCurrentField(std::move(x), std::move(y), Eigen::VectorXd::Zero(1), std::vector<Eigen::MatrixXd>{std::move(u)},
                       std::vector<Eigen::MatrixXd>{std::move(v)}, policy) {}

GridCurrentField::GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd t,
                                   std::vector<Eigen::MatrixXd> u, std::vector<Eigen::MatrixXd> v, OutOfDomain policy)
    : GridCurrentField(std::move(x), std::move(y), Eigen::VectorXd::Zero(1), std::move(t), std::move(u), std::move(v),
                       policy) {}

GridCurrentField::GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd z, Eigen::VectorXd t,
                                   std::vector<Eigen::MatrixXd> u, std::vector<Eigen::MatrixXd> v, OutOfDomain policy)
    : x_(std::move(x)), y_(std::move(y)), policy_(policy) {
    detail::check_axis("x", x_, 2);
    detail::check_axis("y", y_, 2);
    values_ = detail::GriddedValues(x_.size(), y_.size(), std::move(z), std::move(t), u, v);
    x_step_ = detail::even_step(x_);
    y_step_ = detail::even_step(y_);
}

void GridCurrentField::throw_outside(double x, double y, double t) const {
    const Eigen::VectorXd& ts = values_.t();
    throw DomainError("GridCurrentField: point (x = " + detail::to_text(x) + ", y = " + detail::to_text(y) +
                      ", t = " + detail::to_text(t) + ") is outside the field's domain x in [" +
                      detail::to_text(x_(0)) + ", " + detail::to_text(x_(x_.size() - 1)) + "], y in [" +
                      detail::to_text(y_(0)) + ", " + detail::to_text(y_(y_.size() - 1)) + "], t in [" +
                      detail::to_text(ts(0)) + ", " + detail::to_text(ts(ts.size() - 1)) + "] s");
}

Velocity2 GridCurrentField::lookup(double x, double y, double z, double t, bool raise) const {
    Eigen::Index i = 0, j = 0, n = 0;
    double fx = 0.0, fy = 0.0, ft = 0.0;
    const bool in_x = detail::locate_on_axis(x_, x, i, fx, x_step_);
    const bool in_y = detail::locate_on_axis(y_, y, j, fy, y_step_);
    const bool in_t = values_.time_bracket(t, n, ft);
    if (!(in_x && in_y && in_t)) {
        if (policy_ == OutOfDomain::Zero) return Velocity2::Zero();
        if (policy_ == OutOfDomain::Error) {
            if (raise) throw_outside(x, y, t);
            return Velocity2::Constant(std::numeric_limits<double>::quiet_NaN());
        }
    }
    return values_.at(i, j, fx, fy, z, n, ft);
}

Velocity2 GridCurrentField::velocity(double x, double y, double z, double t) const { return lookup(x, y, z, t, true); }

bool GridCurrentField::region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double, double) const {
    if (values_.has_nan()) return false;  // land somewhere: not worth locating it here
    if (policy_ != OutOfDomain::Error) return true;
    return lo.x() >= x_(0) && hi.x() <= x_(x_.size() - 1) && lo.y() >= y_(0) && hi.y() <= y_(y_.size() - 1);
}

Velocity2 GridCurrentField::sample(double x, double y, double z, double t) const { return lookup(x, y, z, t, false); }

}  // namespace auvplan
