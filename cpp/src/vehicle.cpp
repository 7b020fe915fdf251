#include "auvplan/vehicle.hpp"

#include "auvplan/detail/check.hpp"

namespace auvplan {

Vehicle Vehicle::unconstrained(double speed) {
    Vehicle v;
    v.speed = speed;
    v.surge_max = v.sway_max = v.pitch_max = v.yaw_rate_max = v.crab_angle_max = kInf;
    v.validate();
    return v;
}

void Vehicle::validate() const {
    detail::require_positive("speed", speed);
    detail::require_limit("surge_max", surge_max);
    detail::require_limit("sway_max", sway_max);
    detail::require_limit("pitch_max", pitch_max);
    detail::require_limit("yaw_rate_max", yaw_rate_max);
    detail::require_limit("crab_angle_max", crab_angle_max);
}

}  // namespace auvplan
