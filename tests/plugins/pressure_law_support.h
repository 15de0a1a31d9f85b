// The shipped examples' pressure law written out independently of ftb.cylinder_pressure (the
// paper's eqs. 13-18 in peak form with the examples' parameters) and the indicated work it does
// per cycle on the slider-crank of examples/slider_crank (closed-form kinematics).
#pragma once

#include <cmath>

namespace ftb::host::test {

constexpr double kExamplePi = 3.14159265358979323846;
constexpr double kCrankRadius_m = 26.9e-3, kRodLength_m = 105e-3, kPistonArea_m2 = 4633e-6;

/// Gauge pressure [Pa] at cycle angle theta [deg] of a firing cycle: P1 = -50 kPa at 90 deg,
/// P2 = 40 kPa at 630 deg (sigma 30 deg), P3 = 11.5 MPa at 373 deg, sigma3 = 20 deg, n = 6.
inline double examplePressure(double theta_deg) {
  auto g = [](double th, double mu, double sigma) {
    return std::exp(-(th - mu) * (th - mu) / (2 * sigma * sigma));
  };
  if (theta_deg < 180) return -50e3 * g(theta_deg, 90, 30);
  if (theta_deg < 373) return 11.5e6 * std::pow(g(theta_deg, 373, 20), 6);
  if (theta_deg < 540) return 11.5e6 * g(theta_deg, 373, 20);
  return 40e3 * g(theta_deg, 630, 30);
}

/// Work [J] of the gas on the piston over one firing cycle, W = -∮ p A dx/dθ dθ with the pin
/// position x(θ) = r cos θ + sqrt(l² - r² sin² θ) (crank angle 0 = intake TDC); midpoint rule on
/// 10⁶ panels (error < 1e-9 relative).
inline double exampleIndicatedWorkPerCycle() {
  const int n = 1000000;
  const double r = kCrankRadius_m, l = kRodLength_m, dth = 4 * kExamplePi / n;
  double w = 0;
  for (int k = 0; k < n; ++k) {
    const double th = (k + 0.5) * dth, s = std::sin(th), c = std::cos(th);
    const double dx = -r * s - r * r * s * c / std::sqrt(l * l - r * r * s * s);
    w -= examplePressure(std::fmod(th * 180 / kExamplePi, 720.0)) * kPistonArea_m2 * dx * dth;
  }
  return w;
}

}  // namespace ftb::host::test
