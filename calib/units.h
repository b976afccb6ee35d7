#pragma once
// Unit conversions. Inside rigidcal every length is in metres and every angle in radians; these
// constants convert at the edges only (configuration files, reports, tables), by multiplication:
//
//   const double error_mm = error_m * kMmPerM;
//   const double angle_rad = angle_deg * kRadPerDeg;
//
// C++17-compatible (rig/ros/ is built as C++17 for ROS 1's headers): no <numbers>.

namespace rigidcal {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

inline constexpr double kMmPerM = 1e3;
inline constexpr double kMPerMm = 1e-3;
inline constexpr double kUmPerM = 1e6;

inline constexpr double kMsPerS = 1e3;

}  // namespace rigidcal
