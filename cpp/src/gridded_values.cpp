#include "auvplan/detail/gridded_values.hpp"

#include <algorithm>

#include "auvplan/detail/check.hpp"

namespace auvplan::detail {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_snapshot(const std::string& name, const Eigen::MatrixXd& m, Eigen::Index ny, Eigen::Index nx) {
    if (m.rows() != ny || m.cols() != nx)
        fail_argument(name + ".shape", "(" + std::to_string(m.rows()) + "," + std::to_string(m.cols()) + ")",
                      "must be (ny, nx) = (" + std::to_string(ny) + "," + std::to_string(nx) + ")");
    for (Eigen::Index j = 0; j < m.rows(); ++j)
        for (Eigen::Index i = 0; i < m.cols(); ++i)
            if (std::isinf(m(j, i)))
                fail_argument(name + "[" + std::to_string(j) + "," + std::to_string(i) + "]", m(j, i),
                              "must be finite, or NaN where there is no water or no data");
}
}  // namespace

void check_axis(const std::string& name, const Eigen::VectorXd& axis, Eigen::Index min_size) {
    if (axis.size() < min_size)
        fail_argument(name + ".size", axis.size(), "needs at least " + std::to_string(min_size) + " entries");
    for (Eigen::Index i = 0; i < axis.size(); ++i) {
        if (!std::isfinite(axis(i))) fail_argument(name + "[" + std::to_string(i) + "]", axis(i), "must be finite");
        if (i > 0 && !(axis(i) > axis(i - 1)))
            fail_argument(name + "[" + std::to_string(i) + "]", axis(i),
                          "axis must be strictly increasing (previous " + to_text(axis(i - 1)) + ")");
    }
}

bool locate_on_axis(const Eigen::VectorXd& axis, double q, Eigen::Index& i, double& frac, double step) {
    const Eigen::Index n = axis.size();
    bool inside = true;
    if (!(q >= axis(0))) { q = axis(0); inside = false; }  // also catches NaN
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

double even_step(const Eigen::VectorXd& axis) {
    const Eigen::Index n = axis.size();
    const double step = (axis(n - 1) - axis(0)) / static_cast<double>(n - 1);
    for (Eigen::Index k = 0; k < n; ++k)
        if (std::abs(axis(k) - (axis(0) + step * static_cast<double>(k))) > 1e-9 * step) return 0.0;
    return step;
}

GriddedValues::GriddedValues(Eigen::Index nx, Eigen::Index ny, Eigen::VectorXd z, Eigen::VectorXd t,
                             const std::vector<Eigen::MatrixXd>& u, const std::vector<Eigen::MatrixXd>& v)
    : nx_(nx), ny_(ny), z_(std::move(z)), t_(std::move(t)) {
    check_axis("z", z_, 1);
    check_axis("t", t_, 1);
    const auto nt = static_cast<std::size_t>(t_.size()), nz = static_cast<std::size_t>(z_.size());
    const std::string shape = nz > 1 ? "t.size * z.size = " + std::to_string(nt * nz) : "t.size = " + std::to_string(nt);
    if (u.size() != nt * nz) fail_argument("u.shape[0]", u.size(), "must equal " + shape);
    if (v.size() != nt * nz) fail_argument("v.shape[0]", v.size(), "must equal " + shape);
    for (std::size_t k = 0; k < nt * nz; ++k) {
        check_snapshot(nt * nz > 1 ? "u[" + std::to_string(k) + "]" : "u", u[k], ny_, nx_);
        check_snapshot(nt * nz > 1 ? "v[" + std::to_string(k) + "]" : "v", v[k], ny_, nx_);
    }
    const auto sx = static_cast<std::size_t>(nx_), sy = static_cast<std::size_t>(ny_);
    uv_.resize(2 * nt * nz * sx * sy);
    for (std::size_t k = 0; k < nt * nz; ++k)
        for (std::size_t j = 0; j < sy; ++j)
            for (std::size_t i = 0; i < sx; ++i) {
                const std::size_t at = 2 * ((k * sy + j) * sx + i);
                const auto jj = static_cast<Eigen::Index>(j), ii = static_cast<Eigen::Index>(i);
                // A node is land when either component is missing: both become NaN.
                const bool wet = std::isfinite(u[k](jj, ii)) && std::isfinite(v[k](jj, ii));
                uv_[at] = wet ? u[k](jj, ii) : kNaN;
                uv_[at + 1] = wet ? v[k](jj, ii) : kNaN;
                has_nan_ = has_nan_ || !wet;
            }
}

bool GriddedValues::time_bracket(double t, Eigen::Index& n, double& ft) const {
    n = 0;
    ft = 0.0;
    if (t_.size() <= 1) return true;
    return locate_on_axis(t_, t, n, ft);
}

Eigen::Vector2d GriddedValues::wet_bilinear(const double* lo, const double* hi, double fx, double fy) const {
    // The nearest node decides land; then only wet corners contribute.
    const double* nearest = (fy < 0.5 ? lo : hi) + (fx < 0.5 ? 0 : 2);
    if (std::isnan(nearest[0])) return {kNaN, kNaN};
    const double gx = 1.0 - fx, gy = 1.0 - fy;
    const double* corner[4] = {lo, lo + 2, hi, hi + 2};
    const double weight[4] = {gx * gy, fx * gy, gx * fy, fx * fy};
    double su = 0.0, sv = 0.0, sw = 0.0;
    for (int c = 0; c < 4; ++c) {
        if (std::isnan(corner[c][0])) continue;
        su += weight[c] * corner[c][0];
        sv += weight[c] * corner[c][1];
        sw += weight[c];
    }
    return {su / sw, sv / sw};  // sw >= 1/4: the nearest corner is wet
}

Eigen::Vector2d GriddedValues::bilinear(Eigen::Index snapshot, Eigen::Index i, Eigen::Index j, double fx,
                                        double fy) const {
    const double* lo = uv_.data() + 2 * ((snapshot * ny_ + j) * nx_ + i);
    const double* hi = lo + 2 * nx_;
    const double gx = 1.0 - fx, gy = 1.0 - fy;
    const Eigen::Vector2d c((lo[0] * gx + lo[2] * fx) * gy + (hi[0] * gx + hi[2] * fx) * fy,
                            (lo[1] * gx + lo[3] * fx) * gy + (hi[1] * gx + hi[3] * fx) * fy);
    // A NaN corner makes the plain sum NaN (0 * NaN included): only then the careful path.
    if (!has_nan_ || !std::isnan(c.x())) return c;
    return wet_bilinear(lo, hi, fx, fy);
}

Eigen::Vector2d GriddedValues::at(Eigen::Index i, Eigen::Index j, double fx, double fy, double z, Eigen::Index n,
                                  double ft) const {
    Eigen::Index l = 0;
    double fz = 0.0;
    if (z_.size() > 1) locate_on_axis(z_, z, l, fz);  // clamped to the levels
    const Eigen::Index nz = z_.size();
    auto at_depth = [&](Eigen::Index time) {
        Eigen::Vector2d c = bilinear(time * nz + l, i, j, fx, fy);
        if (fz > 0.0) c = (1.0 - fz) * c + fz * bilinear(time * nz + l + 1, i, j, fx, fy);
        return c;
    };
    Eigen::Vector2d c = at_depth(n);
    if (ft > 0.0) c = (1.0 - ft) * c + ft * at_depth(n + 1);
    return c;
}

}  // namespace auvplan::detail
