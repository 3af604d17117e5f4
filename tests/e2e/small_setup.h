#pragma once
// The setup file of the small CLI tests: a 200 × 24 px sensor on [Sole2019]'s distances (as
// tests/simulate/test_captures.h), lights at 0°, −20° and −40°.
namespace photogonio::test {

inline constexpr const char* kSmallSetupThreeLights = R"(
[cylinder]
radius_mm = 56.0

[camera]
distance_mm = 630.0
focal_px = 900.0
width_px = 200
height_px = 24

[[light]]
id = "L0"
theta_deg = 0.0
distance_mm = 1922.0

[[light]]
id = "L-20"
theta_deg = -20.0
distance_mm = 1922.0

[[light]]
id = "L-40"
theta_deg = -40.0
distance_mm = 1922.0
)";

}  // namespace photogonio::test
