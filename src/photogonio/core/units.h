#pragma once
// Unit conversions and constants. Interfaces use degrees, millimetres, nanometres, seconds;
// computations use radians.
#include <limits>
#include <numbers>

namespace photogonio {

inline constexpr double kPi = std::numbers::pi;
// "Not known" or "not defined" in a double field.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

}  // namespace photogonio
