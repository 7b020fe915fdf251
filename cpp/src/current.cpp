#include "auvplan/current.hpp"

#include <algorithm>
#include <cmath>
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

namespace {

void check_axis(const std::string& name, const Eigen::VectorXd& axis, Eigen::Index min_size) {
    if (axis.size() < min_size)
        detail::fail_argument(name + ".size", axis.size(), "needs at least " + std::to_string(min_size) + " entries");
    for (Eigen::Index i = 0; i < axis.size(); ++i) {
        if (!std::isfinite(axis(i)))
            detail::fail_argument(name + "[" + std::to_string(i) + "]", axis(i), "must be finite");
        if (i > 0 && !(axis(i) > axis(i - 1)))
            detail::fail_argument(name + "[" + std::to_string(i) + "]", axis(i),
                                  "axis must be strictly increasing (previous " + detail::to_text(axis(i - 1)) + ")");
    }
}

void check_snapshot(const std::string& name, const Eigen::MatrixXd& m, Eigen::Index ny, Eigen::Index nx) {
    if (m.rows() != ny || m.cols() != nx)
        detail::fail_argument(name + ".shape", "(" + std::to_string(m.rows()) + "," + std::to_string(m.cols()) + ")",
                              "must be (ny, nx) = (" + std::to_string(ny) + "," + std::to_string(nx) + ")");
    for (Eigen::Index j = 0; j < m.rows(); ++j)
        for (Eigen::Index i = 0; i < m.cols(); ++i)
            if (std::isinf(m(j, i)))
                detail::fail_argument(name + "[" + std::to_string(j) + "," + std::to_string(i) + "]", m(j, i),
                                      "must be finite, or NaN where there is no water or no data");
}

/// The cell i and fraction of q on an increasing axis; false (q clamped) outside it. An evenly
/// spaced axis (step > 0) is indexed directly instead of searched.
inline bool locate(const Eigen::VectorXd& axis, double q, Eigen::Index& i, double& frac, double step = 0.0) {
    const Eigen::Index n = axis.size();  // >= 2: a one-entry time axis is steady and never located
    bool inside = true;
    if (!(q >= axis(0))) { q = axis(0); inside = false; }            // also catches NaN
    else if (q > axis(n - 1)) { q = axis(n - 1); inside = false; }
    if (step > 0.0) {
        i = std::min<Eigen::Index>(static_cast<Eigen::Index>((q - axis(0)) / step), n - 2);
        // Round-off at a cell boundary: step to the cell that really holds q.
        if (q < axis(i) && i > 0) --i;
        else if (q > axis(i + 1) && i < n - 2) ++i;
    } else {
        const double* begin = axis.data();
        const double* it = std::upper_bound(begin, begin + n, q);
        i = std::clamp<Eigen::Index>((it - begin) - 1, 0, n - 2);
    }
    frac = (q - axis(i)) / (axis(i + 1) - axis(i));
    return inside;
}

/// The spacing of an evenly spaced axis (to 1e-9 of a cell), 0 when uneven.
double even_step(const Eigen::VectorXd& axis) {
    const Eigen::Index n = axis.size();
    const double step = (axis(n - 1) - axis(0)) / static_cast<double>(n - 1);
    for (Eigen::Index k = 0; k < n; ++k)
        if (std::abs(axis(k) - (axis(0) + step * static_cast<double>(k))) > 1e-9 * step) return 0.0;
    return step;
}

}  // namespace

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
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), t_(std::move(t)), u_(std::move(u)), v_(std::move(v)),
      policy_(policy) {
    check_axis("x", x_, 2);
    check_axis("y", y_, 2);
    check_axis("z", z_, 1);
    check_axis("t", t_, 1);
    const auto nt = static_cast<std::size_t>(t_.size()), nz = static_cast<std::size_t>(z_.size());
    const std::string shape = nz > 1 ? "t.size * z.size = " + std::to_string(nt * nz) : "t.size = " + std::to_string(nt);
    if (u_.size() != nt * nz) detail::fail_argument("u.shape[0]", u_.size(), "must equal " + shape);
    if (v_.size() != nt * nz) detail::fail_argument("v.shape[0]", v_.size(), "must equal " + shape);
    for (std::size_t k = 0; k < nt * nz; ++k) {
        check_snapshot(nt * nz > 1 ? "u[" + std::to_string(k) + "]" : "u", u_[k], y_.size(), x_.size());
        check_snapshot(nt * nz > 1 ? "v[" + std::to_string(k) + "]" : "v", v_[k], y_.size(), x_.size());
    }
    x_step_ = even_step(x_);
    y_step_ = even_step(y_);
    const Eigen::Index nx = x_.size(), ny = y_.size();
    uv_.resize(2 * nt * nz * static_cast<std::size_t>(nx * ny));
    for (std::size_t k = 0; k < nt * nz; ++k)
        for (Eigen::Index j = 0; j < ny; ++j)
            for (Eigen::Index i = 0; i < nx; ++i) {
                const std::size_t at = 2 * ((k * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j)) *
                                                static_cast<std::size_t>(nx) + static_cast<std::size_t>(i));
                uv_[at] = u_[k](j, i);
                uv_[at + 1] = v_[k](j, i);
            }
}

void GridCurrentField::throw_outside(double x, double y, double t) const {
    throw DomainError("GridCurrentField: point (x = " + detail::to_text(x) + ", y = " + detail::to_text(y) +
                      ", t = " + detail::to_text(t) + ") is outside the field's domain x in [" +
                      detail::to_text(x_(0)) + ", " + detail::to_text(x_(x_.size() - 1)) + "], y in [" +
                      detail::to_text(y_(0)) + ", " + detail::to_text(y_(y_.size() - 1)) + "], t in [" +
                      detail::to_text(t_(0)) + ", " + detail::to_text(t_(t_.size() - 1)) + "]");
}

Velocity2 GridCurrentField::velocity(double x, double y, double z, double t) const {
    Eigen::Index i = 0, j = 0, n = 0, l = 0;
    double fx = 0.0, fy = 0.0, ft = 0.0, fz = 0.0;
    if (z_.size() > 1) locate(z_, z, l, fz);  // clamped to the levels
    const bool in_x = locate(x_, x, i, fx, x_step_);
    const bool in_y = locate(y_, y, j, fy, y_step_);
    const bool in_t = t_.size() <= 1 || locate(t_, t, n, ft);  // a steady field has every time
    if (!(in_x && in_y && in_t)) {
        if (policy_ == OutOfDomain::Zero) return Velocity2::Zero();
        if (policy_ == OutOfDomain::Error) throw_outside(x, y, t);
    }
    // u and v interleaved per node, snapshot by snapshot: a cell's four corners are two runs
    // of four doubles.
    const Eigen::Index nx = x_.size(), ny = y_.size();
    auto bilinear = [&](Eigen::Index snapshot) {
        const double* lo = uv_.data() + 2 * ((snapshot * ny + j) * nx + i);
        const double* hi = lo + 2 * nx;
        const double gx = 1.0 - fx, gy = 1.0 - fy;
        return Velocity2((lo[0] * gx + lo[2] * fx) * gy + (hi[0] * gx + hi[2] * fx) * fy,
                         (lo[1] * gx + lo[3] * fx) * gy + (hi[1] * gx + hi[3] * fx) * fy);
    };
    const Eigen::Index nz = z_.size();
    auto at_depth = [&](Eigen::Index time) {
        Velocity2 c = bilinear(time * nz + l);
        if (fz > 0.0) c = (1.0 - fz) * c + fz * bilinear(time * nz + l + 1);
        return c;
    };
    Velocity2 c = at_depth(n);
    if (ft > 0.0) c = (1.0 - ft) * c + ft * at_depth(n + 1);
    return c;
}

}  // namespace auvplan
