#include "auvplan/path_problem.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/QR>

#include "auvplan/bspline.hpp"
#include "auvplan/detail/check.hpp"

namespace auvplan {

namespace {
/// Points of a polyline evenly spaced in arc length (m >= 2), and the parameters they stand at.
Eigen::MatrixX3d resample_polyline(const Eigen::Ref<const Eigen::MatrixX3d>& poly, int m) {
    std::vector<double> cum{0.0};
    for (Eigen::Index k = 1; k < poly.rows(); ++k) cum.push_back(cum.back() + (poly.row(k) - poly.row(k - 1)).norm());
    Eigen::MatrixX3d out(m, 3);
    std::size_t seg = 1;
    for (int i = 0; i < m; ++i) {
        const double s = cum.back() * i / (m - 1);
        while (seg + 1 < cum.size() && cum[seg] < s) ++seg;
        const double span = cum[seg] - cum[seg - 1];
        const double f = span > 0.0 ? std::clamp((s - cum[seg - 1]) / span, 0.0, 1.0) : 0.0;
        out.row(i) = poly.row(static_cast<Eigen::Index>(seg) - 1) +
                     f * (poly.row(static_cast<Eigen::Index>(seg)) - poly.row(static_cast<Eigen::Index>(seg) - 1));
    }
    return out;
}
}  // namespace

bool MapBounds::contains(const Eigen::Vector3d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max && p.z() >= z_min && p.z() <= z_max;
}

void MapBounds::validate() const {
    for (const auto& [name, lo, hi] : {std::tuple<const char*, double, double>{"map.x", x_min, x_max},
                                       {"map.y", y_min, y_max}, {"map.z", z_min, z_max}}) {
        if (std::isnan(lo) || std::isnan(hi) || !(lo < hi))
            detail::fail_argument(name, "[" + detail::to_text(lo) + ", " + detail::to_text(hi) + "]",
                                  "needs min < max");
    }
}

void LocalPathProblemOptions::validate() const {
    constexpr int kMaxControlPoints = 1000, kMaxSamples = 100000;  // bounds on memory and time, checked first
    if (control_points < 1 || control_points > kMaxControlPoints)
        detail::fail_argument("control_points", control_points,
                              "must lie in [1, " + std::to_string(kMaxControlPoints) + "]");
    if (samples > kMaxSamples)
        detail::fail_argument("samples", samples, "must be at most " + std::to_string(kMaxSamples));
    if (degree < 1) detail::fail_argument("degree", degree, "must be at least 1");
    if (control_points + 2 < degree + 1)
        detail::fail_argument("degree", degree,
                              "needs at most control_points + 1 = " + std::to_string(control_points + 1));
    if (samples < 3) detail::fail_argument("samples", samples, "must be at least 3");
    detail::require_non_negative("along_margin", along_margin);
    detail::require_non_negative("cross_margin", cross_margin);
    detail::require_non_negative("depth_margin", depth_margin);
    if (!(along_margin > 0.0 || cross_margin > 0.0))
        detail::fail_argument("cross_margin", cross_margin, "and along_margin cannot both be 0 (no window)");
    map.validate();
    cost.validate();
}

LocalPathProblem::LocalPathProblem(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                                   const Vehicle& vehicle, LocalPathProblemOptions options)
    : start_(start), goal_(goal), field_(field), vehicle_(vehicle), options_(std::move(options)) {
    options_.validate();
    vehicle_.validate();
    if (!start_.allFinite()) detail::fail_argument("start", "non-finite", "must be finite");
    if (!goal_.allFinite()) detail::fail_argument("goal", "non-finite", "must be finite");
    if ((goal_ - start_).norm() == 0.0) detail::fail_argument("goal", "equal to start", "a leg needs two points");
    if (!options_.map.contains(start_)) detail::fail_argument("start", "outside the map", "must lie in the map");
    if (!options_.map.contains(goal_)) detail::fail_argument("goal", "outside the map", "must lie in the map");

    const Eigen::Vector2d h = (goal_ - start_).head<2>();
    if (h.norm() > 0.0) {
        along_dir_ = h.normalized();
        length_ = h.norm();
    } else {  // a vertical leg: any horizontal frame, the window scaled by the depth change
        along_dir_ = Eigen::Vector2d::UnitX();
        length_ = (goal_ - start_).norm();
    }
    cross_dir_ = Eigen::Vector2d(-along_dir_.y(), along_dir_.x());

    const int n = options_.control_points, c = coordinates();
    lower_.resize(n * c);
    upper_.resize(n * c);
    const double z_lo = std::max(std::min(start_.z(), goal_.z()) - options_.depth_margin, options_.map.z_min);
    const double z_hi = std::min(std::max(start_.z(), goal_.z()) + options_.depth_margin, options_.map.z_max);
    for (int i = 0; i < n; ++i) {
        lower_(c * i) = -options_.along_margin * length_;
        upper_(c * i) = (1.0 + options_.along_margin) * length_;
        lower_(c * i + 1) = -options_.cross_margin * length_;
        upper_(c * i + 1) = options_.cross_margin * length_;
        if (c == 3) {
            lower_(c * i + 2) = z_lo;
            upper_(c * i + 2) = z_hi;
        }
    }
    // A zero-width side (cross_margin 0 or a flat depth window) still needs lower < upper.
    for (Eigen::Index k = 0; k < lower_.size(); ++k)
        if (!(upper_(k) > lower_(k))) upper_(k) = lower_(k) + 1e-9 * length_;

    const BSpline shape(Eigen::MatrixX3d::Zero(n + 2, 3), options_.degree);
    const Eigen::MatrixXd basis = shape.basis_matrix(Eigen::VectorXd::LinSpaced(options_.samples, 0.0, 1.0));
    const int width = options_.degree + 1;
    weights_.resize(basis.rows(), width);
    for (Eigen::Index k = 0; k < basis.rows(); ++k) {
        Eigen::Index first = 0;
        while (first < basis.cols() && basis(k, first) == 0.0) ++first;
        first = std::min<Eigen::Index>(first, basis.cols() - width);
        first_.push_back(first);
        weights_.row(k) = basis.row(k).segment(first, width);
    }
}

int LocalPathProblem::dimension() const { return options_.control_points * coordinates(); }

Eigen::Vector3d LocalPathProblem::to_world(double along, double cross, double depth) const {
    const Eigen::Vector2d p = start_.head<2>() + along * along_dir_ + cross * cross_dir_;
    return {p.x(), p.y(), depth};
}

Eigen::MatrixX3d LocalPathProblem::control_points(const Eigen::VectorXd& x) const {
    const int n = options_.control_points, c = coordinates();
    if (x.size() != n * c)
        detail::fail_argument("x.size", x.size(), "must equal the dimension (" + std::to_string(n * c) + ")");
    Eigen::MatrixX3d cp(n + 2, 3);
    cp.row(0) = start_.transpose();
    cp.row(n + 1) = goal_.transpose();
    const MapBounds& m = options_.map;
    for (int i = 0; i < n; ++i) {
        const double depth =
            c == 3 ? x(c * i + 2) : start_.z() + (goal_.z() - start_.z()) * (i + 1.0) / (n + 1.0);
        const Eigen::Vector3d p = to_world(x(c * i), x(c * i + 1), depth);
        cp.row(i + 1) << std::clamp(p.x(), m.x_min, m.x_max), std::clamp(p.y(), m.y_min, m.y_max),
            std::clamp(p.z(), m.z_min, m.z_max);
    }
    return cp;
}

Eigen::MatrixX3d LocalPathProblem::sampled(const Eigen::VectorXd& x) const {
    const Eigen::MatrixX3d cp = control_points(x);
    Eigen::MatrixX3d p(weights_.rows(), 3);
    for (Eigen::Index k = 0; k < p.rows(); ++k)
        p.row(k) = weights_.row(k) * cp.middleRows(first_[static_cast<std::size_t>(k)], weights_.cols());
    // Control points that coincide can make samples repeat; drop them (the path is unchanged).
    const double tiny = 1e-9 * length_;
    const Eigen::Index last = p.rows() - 1;
    Eigen::Index kept = 1;
    for (Eigen::Index k = 1; k < last; ++k)
        if ((p.row(k) - p.row(kept - 1)).norm() > tiny) p.row(kept++) = p.row(k);
    if (kept > 1 && (p.row(last) - p.row(kept - 1)).norm() <= tiny) --kept;  // the goal closes the path
    p.row(kept++) = p.row(last);
    p.conservativeResize(kept, 3);
    return p;
}

PathCost LocalPathProblem::evaluate_cost(const Eigen::VectorXd& x) const {
    return path_cost(sampled(x), field_, vehicle_, options_.cost);
}

Evaluation LocalPathProblem::evaluate(const Eigen::VectorXd& x) const {
    const PathCost c = evaluate_cost(x);
    return {c.cost, c.violations.total()};
}

Eigen::MatrixX3d LocalPathProblem::path(const Eigen::VectorXd& x, int m) const {
    return BSpline(control_points(x), options_.degree).sample_arc_length(m);
}

Eigen::VectorXd LocalPathProblem::straight() const {
    const int n = options_.control_points, c = coordinates();
    const Eigen::Vector2d h = (goal_ - start_).head<2>();
    Eigen::VectorXd x(n * c);
    for (int i = 0; i < n; ++i) {
        const double f = (i + 1.0) / (n + 1.0);
        x(c * i) = f * h.dot(along_dir_);
        x(c * i + 1) = 0.0;
        if (c == 3) x(c * i + 2) = start_.z() + f * (goal_.z() - start_.z());
    }
    return x.cwiseMax(lower_).cwiseMin(upper_);
}

Eigen::VectorXd LocalPathProblem::fit(const Eigen::Ref<const Eigen::MatrixX3d>& polyline) const {
    if (polyline.rows() < 2) detail::fail_argument("polyline.shape[0]", polyline.rows(), "needs at least 2 points");
    if (!polyline.allFinite()) detail::fail_argument("polyline", "non-finite entry", "must be finite");
    const int n = options_.control_points, c = coordinates();
    // Pin the ends to the leg's, whatever the polyline's ends are.
    Eigen::MatrixX3d poly = polyline;
    poly.row(0) = start_.transpose();
    poly.row(poly.rows() - 1) = goal_.transpose();
    const int m = std::max(8 * (n + 2), 16);
    const Eigen::MatrixX3d target = resample_polyline(poly, m);
    const BSpline shape(Eigen::MatrixX3d::Zero(n + 2, 3), options_.degree);
    // Least squares at parameters u; the first guess (u even, like the target in arc length)
    // is then corrected: each target point takes the parameter of the curve's nearest point
    // (searched forward, so the order is kept), and the fit is solved again. Without the
    // correction a tight turn of the polyline comes out cut short.
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(m, 0.0, 1.0);
    Eigen::MatrixXd cp;
    constexpr int kCorrections = 3;
    for (int pass = 0;; ++pass) {
        const Eigen::MatrixXd b = shape.basis_matrix(u);
        const Eigen::MatrixXd rhs = target - b.col(0) * start_.transpose() - b.col(n + 1) * goal_.transpose();
        cp = b.middleCols(1, n).colPivHouseholderQr().solve(rhs);
        if (pass == kCorrections) break;
        Eigen::MatrixX3d all(n + 2, 3);
        all.row(0) = start_.transpose();
        all.middleRows(1, n) = cp;
        all.row(n + 1) = goal_.transpose();
        const BSpline curve(all, options_.degree);
        const int dense = 8 * m, window = 32;
        const Eigen::VectorXd du = Eigen::VectorXd::LinSpaced(dense, 0.0, 1.0);
        Eigen::MatrixX3d pts(dense, 3);
        for (int k = 0; k < dense; ++k) pts.row(k) = curve.evaluate(du(k)).transpose();
        int at = 0;
        for (int j = 1; j + 1 < m; ++j) {
            int best = at;
            double d2 = (pts.row(at) - target.row(j)).squaredNorm();
            for (int k = at + 1; k < std::min(dense, at + window); ++k) {
                const double e = (pts.row(k) - target.row(j)).squaredNorm();
                if (e < d2) {
                    d2 = e;
                    best = k;
                }
            }
            at = best;
            u(j) = du(at);
        }
    }
    Eigen::VectorXd x(n * c);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d rel = cp.row(i).head<2>().transpose() - start_.head<2>();
        x(c * i) = rel.dot(along_dir_);
        x(c * i + 1) = rel.dot(cross_dir_);
        if (c == 3) x(c * i + 2) = cp(i, 2);
    }
    return x.cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace auvplan
