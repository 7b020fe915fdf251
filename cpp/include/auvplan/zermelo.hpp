#pragma once
// Zermelo navigation problems with known optima: ground truth for the path planners. Each case
// is a leg through an analytic field at water speed V with the minimum time known in closed form
// or from the literature.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"

namespace auvplan {

/// Linear shear u = rate·y, v = 0: the classic Zermelo example with a closed-form optimum.
class LinearShearField final : public CurrentField {
public:
    explicit LinearShearField(double rate);
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;
    double rate() const { return rate_; }

private:
    double rate_;
};

/// Bryson & Ho's field (Applied Optimal Control, 1975): c = (y w, -x w), w = exp(-x² - y² + 0.25),
/// a swirl around the origin whose time-optimal crossings have a global and a local optimum.
class BrysonHoField final : public CurrentField {
public:
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;
};

struct ZermeloCase {
    std::string name;
    Eigen::Vector3d start, goal;
    std::shared_ptr<const CurrentField> field;
    double speed;    ///< water speed V (m/s)
    double optimum;  ///< minimum time (s)
    double trap;     ///< a known local optimum that traps solvers (s), 0 when none
};

/// The cases the planners are tested and benchmarked on (docs/reference_planner.md): uniform
/// currents (straight leg optimal), the linear shear u = 0.5 y, a Lamb vortex at the start
/// (Γ = 10 and 50 m²/s, ρ = 2 m: radial motion through the water, optimum exactly the distance
/// over V), and Bryson & Ho's problem (global 3.519740 s, local 3.682008 s). V = 1 m/s.
std::vector<ZermeloCase> zermelo_cases();

}  // namespace auvplan
