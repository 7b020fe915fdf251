#pragma once
// The vehicle: a water-referenced cruise speed and the kinematic limits of eq. 7.
#include <limits>

#include "auvplan/units.hpp"

namespace auvplan {

/// Speed and kinematic limits of an AUV, SI units. A limit of +inf means "not checked".
///
/// Which limits a cost model checks (see evaluate_path):
///  - `paper`: surge_max, sway_max (on eq. 6's v_x, v_y), pitch_max, yaw_rate_max;
///  - `physical`: pitch_max, yaw_rate_max and crab_angle_max (heading through the water versus
///    ground track); surge and sway are not defined in a constant-speed model.
struct Vehicle {
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    double speed = units::knots_to_mps(5.5);          ///< water-referenced speed |v| (m/s)
    double surge_max = units::knots_to_mps(5.25);     ///< v_x,max (m/s), paper model
    double sway_max = units::knots_to_mps(0.97);      ///< |v_y| limit (m/s), paper model
    double pitch_max = units::deg_to_rad(20.0);       ///< |θ| limit (rad)
    double yaw_rate_max = units::deg_to_rad(17.0);    ///< |ψ̇| limit (rad/s)
    double crab_angle_max = kInf;                     ///< |heading - track| limit (rad), off by default

    /// The paper's vehicle: 5.5 kn, surge 5.25 kn, sway ±0.97 kn, pitch 20°, yaw rate ±17 °/s.
    static Vehicle paper() { return Vehicle{}; }
    /// A vehicle with the given speed and no limits at all.
    static Vehicle unconstrained(double speed);

    /// Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

}  // namespace auvplan
