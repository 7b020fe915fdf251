#pragma once
// Unit conversions at the edges of the library. Everything inside is SI (m, s, m/s, rad).

namespace auvplan::units {

/// One international knot in m/s (1852 m per hour).
inline constexpr double kKnot = 1852.0 / 3600.0;
inline constexpr double kPi = 3.14159265358979323846;

constexpr double knots_to_mps(double knots) noexcept { return knots * kKnot; }
constexpr double mps_to_knots(double mps) noexcept { return mps / kKnot; }
constexpr double deg_to_rad(double deg) noexcept { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) noexcept { return rad * 180.0 / kPi; }

}  // namespace auvplan::units
