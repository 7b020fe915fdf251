#include "auvplan/curvilinear_current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/error.hpp"

namespace auvplan {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

CurvilinearCurrentField::CurvilinearCurrentField(Eigen::MatrixXd px, Eigen::MatrixXd py, Eigen::VectorXd z,
                                                 Eigen::VectorXd t, const std::vector<Eigen::MatrixXd>& u,
                                                 const std::vector<Eigen::MatrixXd>& v, OutOfDomain policy)
    : policy_(policy), locator_(std::move(px), std::move(py)) {
    values_ = detail::GriddedValues(locator_.px().cols(), locator_.px().rows(), std::move(z), std::move(t), u, v);
}

void CurvilinearCurrentField::throw_outside(double x, double y, double t, bool in_space) const {
    const Eigen::VectorXd& ts = values_.t();
    if (in_space)
        throw DomainError("CurvilinearCurrentField: t = " + detail::to_text(t) +
                          " s is outside the current data's times [" + detail::to_text(ts(0)) + ", " +
                          detail::to_text(ts(ts.size() - 1)) + "] s (at x = " + detail::to_text(x) +
                          ", y = " + detail::to_text(y) + ")");
    throw DomainError("CurvilinearCurrentField: point (x = " + detail::to_text(x) + ", y = " + detail::to_text(y) +
                      ") is outside the current data's grid (bounding box x in [" + detail::to_text(locator_.x_min()) + ", " +
                      detail::to_text(locator_.px().maxCoeff()) + "], y in [" + detail::to_text(locator_.y_min()) +
                      ", " + detail::to_text(locator_.py().maxCoeff()) + "])");
}

Velocity2 CurvilinearCurrentField::lookup(double x, double y, double z, double t, bool raise) const {
    double gi = 0.0, gj = 0.0;
    Eigen::Index n = 0;
    double ft = 0.0;
    const bool in_t = values_.time_bracket(t, n, ft);
    bool in_space = false;
    if (policy_ == OutOfDomain::Clamp) {
        in_space = locator_.grid_position(x, y, gi, gj);
        if (!std::isfinite(gi)) return Velocity2::Constant(kNaN);  // a non-finite point
    } else {
        in_space = locator_.find_cell(x, y, gi, gj);  // without clamping, no nearest-point search
        if (!(in_space && in_t)) {
            if (policy_ == OutOfDomain::Zero) return Velocity2::Zero();
            if (raise) throw_outside(x, y, t, in_space);
            return Velocity2::Constant(kNaN);
        }
    }
    const Eigen::Index nx = locator_.px().cols(), ny = locator_.px().rows();
    const auto i = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(gi), 0, nx - 2);
    const auto j = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(gj), 0, ny - 2);
    return values_.at(i, j, gi - static_cast<double>(i), gj - static_cast<double>(j), z, n, ft);
}

bool CurvilinearCurrentField::grid_position(double x, double y, double& gi, double& gj) const {
    return locator_.grid_position(x, y, gi, gj);
}

Velocity2 CurvilinearCurrentField::velocity(double x, double y, double z, double t) const {
    return lookup(x, y, z, t, true);
}

Velocity2 CurvilinearCurrentField::sample(double x, double y, double z, double t) const {
    return lookup(x, y, z, t, false);
}

}  // namespace auvplan
