#include "auvplan/bathymetry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/gridded_values.hpp"

namespace auvplan {

Bathymetry::Bathymetry(Eigen::MatrixXd px, Eigen::MatrixXd py, Eigen::MatrixXd depth)
    : locator_(std::move(px), std::move(py)), depth_(std::move(depth)) {
    const Eigen::MatrixXd& x = locator_.px();
    if (depth_.rows() != x.rows() || depth_.cols() != x.cols())
        detail::fail_argument("depth.shape", "(" + std::to_string(depth_.rows()) + "," + std::to_string(depth_.cols()) + ")",
                              "must equal the nodes' shape (" + std::to_string(x.rows()) + "," +
                                  std::to_string(x.cols()) + ")");
    for (Eigen::Index j = 0; j < depth_.rows(); ++j)
        for (Eigen::Index i = 0; i < depth_.cols(); ++i)
            if (std::isinf(depth_(j, i)))
                detail::fail_argument("depth[" + std::to_string(j) + "," + std::to_string(i) + "]", depth_(j, i),
                                      "must be finite, or NaN where there is no data");
    std::vector<double> steps;
    const Eigen::MatrixXd& y = locator_.py();
    for (Eigen::Index j = 0; j < x.rows(); ++j)
        for (Eigen::Index i = 0; i + 1 < x.cols(); ++i) steps.push_back(std::hypot(x(j, i + 1) - x(j, i), y(j, i + 1) - y(j, i)));
    for (Eigen::Index j = 0; j + 1 < x.rows(); ++j)
        for (Eigen::Index i = 0; i < x.cols(); ++i) steps.push_back(std::hypot(x(j + 1, i) - x(j, i), y(j + 1, i) - y(j, i)));
    steps.erase(std::remove_if(steps.begin(), steps.end(), [](double s) { return !(s > 0.0 && std::isfinite(s)); }),
                steps.end());
    if (steps.empty()) detail::fail_argument("px, py", "no two distinct nodes", "the grid spans no area");
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    resolution_ = steps[steps.size() / 2];
}

Bathymetry Bathymetry::regular(const Eigen::VectorXd& x, const Eigen::VectorXd& y, Eigen::MatrixXd depth) {
    detail::check_axis("x", x, 2);
    detail::check_axis("y", y, 2);
    Eigen::MatrixXd px(y.size(), x.size()), py(y.size(), x.size());
    for (Eigen::Index j = 0; j < y.size(); ++j)
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            px(j, i) = x(i);
            py(j, i) = y(j);
        }
    return Bathymetry(std::move(px), std::move(py), std::move(depth));
}

double Bathymetry::depth(double x, double y) const {
    double gi = 0.0, gj = 0.0;
    if (!locator_.find_cell(x, y, gi, gj)) return std::numeric_limits<double>::quiet_NaN();
    const auto i = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(gi), 0, depth_.cols() - 2);
    const auto j = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(gj), 0, depth_.rows() - 2);
    const double a = gi - static_cast<double>(i), b = gj - static_cast<double>(j);
    return (1 - a) * (1 - b) * depth_(j, i) + a * (1 - b) * depth_(j, i + 1) + (1 - a) * b * depth_(j + 1, i) +
           a * b * depth_(j + 1, i + 1);
}

}  // namespace auvplan
