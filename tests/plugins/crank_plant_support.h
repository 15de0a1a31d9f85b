// A first-order crank plant J dω/dt = T_plugin(ω) + T_drive − c ω for the tests of the torque
// plugins (ftb.starter, ftb.dyno_brake), stepped with the host's evaluate/commit protocol, and
// the closed-form solutions of the second-order loops such a plant forms with a PI controller.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "shipped_plugin_support.h"

namespace ftb::host::test {

struct CrankPlant {
  double inertia_kg_m2;           // J
  double damping_N_m_s;           // c
  double drive_torque_N_m = 0.0;  // T_drive: a constant torque of the engine
};

/// One converged step: the crank speed at its end and the plugin's outputs and speed partials.
struct PlantSample {
  double t, omega;
  Evaluation e;
  double residual;  // of the plant equation after the last Newton iteration [N*m]
};

/// The largest |residual| over the samples from index `first` on.
inline double maxResidual(const std::vector<PlantSample>& run, size_t first = 1) {
  double r = 0.0;
  for (size_t k = first; k < run.size(); ++k)
    r = std::max(r, std::abs(run[k].residual));
  return r;
}

/// Implicit Euler on J (w1 − w0)/h = T(w1) + T_drive − c w1, solved by Newton with the plugin's
/// partial d T / d ω (output `torque_output`); every step ends with the evaluate of the converged
/// speed and its commit. `enable` is the value of input 0 (the plugins under test have `enable`
/// as their only input). Each sample keeps the residual after three Newton corrections: an affine
/// law with a right partial leaves none.
inline std::vector<PlantSample> simulatePlant(PluginInstance& inst, const CrankPlant& plant,
                                              double omega0, double h, double t_end,
                                              size_t torque_output = 0, double enable = 1.0) {
  std::vector<PlantSample> out;
  State s;
  s.inputs.assign(1, enable);
  s.crank_speed_rad_s = omega0;
  out.push_back({0.0, omega0, evaluate(inst, s), 0.0});  // the host's evaluate at t0, no commit
  double omega = omega0;
  const long steps = std::lround(t_end / h);
  for (long n = 1; n <= steps; ++n) {
    s.time_s = static_cast<double>(n) * h;
    s.step_size_s = h;
    double w = omega, residual = 0.0;
    for (int it = 0; it < 4; ++it) {
      s.crank_speed_rad_s = w;
      const Evaluation e = evaluate(inst, s);
      const double torque = e.outputs[torque_output];
      residual = plant.inertia_kg_m2 * (w - omega) / h + plant.damping_N_m_s * w - torque -
                 plant.drive_torque_N_m;
      if (it == 3) break;
      const double jac = plant.inertia_kg_m2 / h + plant.damping_N_m_s - e.d_dspeed[torque_output];
      w -= residual / jac;
    }
    omega = w;
    s.crank_speed_rad_s = omega;
    out.push_back({s.time_s, omega, step(inst, s), residual});
  }
  return out;
}

/// x(t) and x'(t) solving a x'' + b x' + k x = 0 with x(0) = x0, x'(0) = v0 (a, b, k > 0): the
/// error or deviation of a PI loop around the first-order plant. Roots by the complex formula,
/// so the under- and overdamped cases are one expression (the critically damped case is
/// excluded).
struct FreeResponse {
  double x, v;
};
inline FreeResponse secondOrderFreeResponse(double a, double b, double k, double x0, double v0,
                                            double t) {
  using C = std::complex<double>;
  const C disc = std::sqrt(C(b * b - 4.0 * a * k, 0.0));
  const C s1 = (-b + disc) / (2.0 * a), s2 = (-b - disc) / (2.0 * a);
  REQUIRE(std::abs(s1 - s2) > 1e-6 * std::abs(s1));
  // x = A e^{s1 t} + B e^{s2 t}: A + B = x0, s1 A + s2 B = v0.
  const C A = (v0 - s2 * x0) / (s1 - s2), B = x0 - A;
  const C e1 = A * std::exp(s1 * t), e2 = B * std::exp(s2 * t);
  return {(e1 + e2).real(), (s1 * e1 + s2 * e2).real()};
}
inline double secondOrderFree(double a, double b, double k, double x0, double v0, double t) {
  return secondOrderFreeResponse(a, b, k, x0, v0, t).x;
}

}  // namespace ftb::host::test
