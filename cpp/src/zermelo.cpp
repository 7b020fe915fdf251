#include "auvplan/zermelo.hpp"

#include <cmath>

#include "auvplan/detail/check.hpp"

namespace auvplan {

LinearShearField::LinearShearField(double rate) : rate_(rate) { detail::require_finite("rate", rate); }

Velocity2 LinearShearField::velocity(double, double y, double, double) const { return {rate_ * y, 0.0}; }

Velocity2 BrysonHoField::velocity(double x, double y, double, double) const {
    const double w = std::exp(-x * x - y * y + 0.25);
    return {y * w, -x * w};
}

std::vector<ZermeloCase> zermelo_cases() {
    // Uniform current: the straight leg at ground speed s = c·d + sqrt(V² - |c|² + (c·d)²).
    auto uniform = [](const std::string& name, double u, double v, const Eigen::Vector3d& goal) {
        const Eigen::Vector2d d = goal.head<2>().normalized(), c(u, v);
        const double cd = c.dot(d), s = cd + std::sqrt(1.0 - c.squaredNorm() + cd * cd);
        return ZermeloCase{name, Eigen::Vector3d::Zero(), goal, std::make_shared<UniformCurrentField>(u, v), 1.0,
                           goal.head<2>().norm() / s, 0.0};
    };
    auto vortex = [](const std::string& name, double circulation) {
        auto f = std::make_shared<LambVortexField>(Eigen::MatrixX2d::Zero(1, 2), Eigen::VectorXd::Constant(1, 2.0),
                                                   Eigen::VectorXd::Constant(1, circulation));
        return ZermeloCase{name, Eigen::Vector3d::Zero(), Eigen::Vector3d(3, 4, 0), f, 1.0, 5.0, 0.0};
    };
    const auto shear = std::make_shared<LinearShearField>(0.5);
    return {
        uniform("uniform (0.5, 0) to (10, 10)", 0.5, 0.0, {10, 10, 0}),
        uniform("uniform (0.3, 0.4) to (10, 0)", 0.3, 0.4, {10, 0, 0}),
        uniform("uniform (0.5, 0) to (-10, 0)", 0.5, 0.0, {-10, 0, 0}),
        {"shear u = 0.5 y to (6, 0)", Eigen::Vector3d::Zero(), {6, 0, 0}, shear, 1.0, 4.939092, 0.0},
        {"shear u = 0.5 y to (5, 2)", Eigen::Vector3d::Zero(), {5, 2, 0}, shear, 1.0, 3.573546, 0.0},
        vortex("Lamb vortex Γ = 10 at the start to (3, 4)", 10.0),
        vortex("Lamb vortex Γ = 50 at the start to (3, 4)", 50.0),
        {"Bryson-Ho (-2, 0) to (0.5, -1.6)", {-2, 0, 0}, {0.5, -1.6, 0}, std::make_shared<BrysonHoField>(), 1.0,
         3.519740, 3.682008},
    };
}

}  // namespace auvplan
