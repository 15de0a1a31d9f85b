// ftb.speed_pi against closed forms: the PI loop around a first-order plant J dw/dt = T - c w,
// simulated with small implicit steps through the plugin's evaluate/commit/partials
// (crank_plant_support.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crank_plant_support.h"
#include "shipped_plugin_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& speedPi() {
  return shipped("speed_pi.so", "ftb.speed_pi");
}

PluginInstance make(const std::vector<std::pair<std::string, std::string>>& kv) {
  return instantiate(speedPi(), "starter", kv);
}

// The steps of a run after the host's evaluate at t0 (which commits nothing).
std::vector<PlantSample> steps(std::vector<PlantSample> run) {
  run.erase(run.begin());
  return run;
}

// d torque / d omega == 0 while enabled: the torque is at a limit.
bool saturated(const PlantSample& s) {
  return s.e.d_dspeed[0] == 0.0;
}

const CrankPlant kPlant{0.01, 0.002};   // a small crank train: J = 0.01 kg m^2, c = 2 mN m s
constexpr double kKp = 0.2, kKi = 2.0;  // zeta = 0.71, omega_0 = 14 rad/s
constexpr double kH = 1e-5;             // 1e-5 s against closed-loop time constants of ~0.1 s
// The discrete loop (backward-Euler plant, integrator updated after the output) is first
// order in h: measured deviations are 7e-5 (step), 6e-6 (ramp) and 8e-6 (saturated run-up) of
// the target. 3e-4 keeps a margin of 4 and still catches a wrong law (a missing integrator or
// a wrong gain is off by percents, a half-step time shift of the reference by ~1e-3).
constexpr double kRelTol = 3e-4;

}  // namespace

TEST_CASE("speed_pi follows the closed-form PI step response on a first-order plant",
          "[plugins][speed_pi]") {
  const double target = 50.0;
  // A ramp rate so high that the reference is a step; limits far away: the loop is linear.
  PluginInstance pi = make({{"target_speed", "50"},
                            {"ramp_rate", "1e12"},
                            {"kp", "0.2"},
                            {"ki", "2"},
                            {"max_torque", "100"},
                            {"min_torque", "-100"}});
  const auto run = steps(simulatePlant(pi, kPlant, 0.0, kH, 0.6));
  // J w'' + (c + kp) w' + ki w = ki r with w(0) = 0 and J w'(0+) = kp r (the P-part jumps).
  const double J = kPlant.inertia_kg_m2, damping = kPlant.damping_N_m_s + kKp;
  REQUIRE(damping * damping < 4.0 * J * kKi);  // underdamped
  double worst = 0.0;
  for (const PlantSample& s : run) {
    REQUIRE(!saturated(s));
    const double exact = target + secondOrderFree(J, damping, kKi, -target, kKp * target / J, s.t);
    worst = std::max(worst, std::abs(s.omega - exact));
  }
  INFO("largest deviation from the closed form: " << worst << " rad/s");
  CHECK(worst < kRelTol * target);
  CHECK(maxResidual(run, 0) < 1e-9);  // the partial -kp made Newton exact
  // The overshoot of the closed form is real (zeta < 1): the test would see a P-only loop.
  CHECK(std::max_element(run.begin(), run.end(), [](auto& a, auto& b) {
          return a.omega < b.omega;
        })->omega > 1.02 * target);
}

TEST_CASE("speed_pi tracks its rate-limited reference like the closed-form ramp response",
          "[plugins][speed_pi]") {
  const double target = 50.0, rate = 200.0, t_ramp = target / rate;
  PluginInstance pi = make({{"target_speed", "50"},
                            {"ramp_rate", "200"},
                            {"kp", "0.2"},
                            {"ki", "2"},
                            {"max_torque", "100"},
                            {"min_torque", "-100"}});
  const auto run = steps(simulatePlant(pi, kPlant, 0.0, kH, t_ramp));
  // r = a t: particular w_p = a t - c a / ki; the deviation from it starts at w(0) - w_p(0) =
  // c a / ki with slope w'(0) - a = -a.
  const double J = kPlant.inertia_kg_m2, c = kPlant.damping_N_m_s, lag = c * rate / kKi;
  REQUIRE((c + kKp) * (c + kKp) < 4.0 * J * kKi);  // underdamped
  double worst = 0.0;
  for (const PlantSample& s : run) {
    REQUIRE(!saturated(s));
    const double exact = rate * s.t - lag + secondOrderFree(J, c + kKp, kKi, lag, -rate, s.t);
    worst = std::max(worst, std::abs(s.omega - exact));
  }
  INFO("largest deviation from the closed form: " << worst << " rad/s");
  CHECK(worst < kRelTol * target);
}

TEST_CASE("speed_pi at its torque limit runs the plant up like the closed form, without windup",
          "[plugins][speed_pi]") {
  const double target = 200.0, t_max = 1.0, h = 1e-4;
  PluginInstance pi = make({{"target_speed", "200"},
                            {"ramp_rate", "1e12"},
                            {"kp", "5"},
                            {"ki", "50"},
                            {"max_torque", "1"}});
  const auto run = steps(simulatePlant(pi, kPlant, 0.0, h, 4.0));
  // Saturated: J w' = Tmax - c w  =>  w = (Tmax/c) (1 - exp(-c t / J)).
  const double J = kPlant.inertia_kg_m2, c = kPlant.damping_N_m_s;
  double worst = 0.0, peak = 0.0;
  size_t saturated_steps = 0;
  for (const PlantSample& s : run) {
    peak = std::max(peak, s.omega);
    if (!saturated(s) || s.e.outputs[0] != t_max) continue;
    ++saturated_steps;
    worst = std::max(worst, std::abs(s.omega - t_max / c * (1 - std::exp(-c * s.t / J))));
  }
  INFO("saturated for " << saturated_steps * h << " s; deviation " << worst << " rad/s");
  CHECK(saturated_steps * h > 2.0);  // the run-up to 200 rad/s takes ~2.5 s at 1 N m
  CHECK(worst < kRelTol * target);
  // Conditional integration kept the integrator at 0 during the 2.5 s of saturation; a
  // windup integrator would hold ~ki * 2.5 s * 100 rad/s = 12,500 N m and overshoot by far.
  INFO("peak " << peak << " rad/s");
  CHECK(peak < 1.005 * target);
  CHECK(run.back().omega == Approx(target).epsilon(1e-3));
}

TEST_CASE("speed_pi's evaluate is pure, its partial is -kp unsaturated and 0 saturated",
          "[plugins][speed_pi]") {
  PluginInstance pi = make({{"target_speed", "100"},
                            {"ramp_rate", "1e12"},
                            {"kp", "0.2"},
                            {"ki", "2"},
                            {"max_torque", "5"}});
  std::vector<double> in{1.0};
  double t1 = 0, t2 = 0, angle[1], speed[1];
  ftb_partials_t partials{sizeof(ftb_partials_t), angle, speed};
  REQUIRE(pi.evaluate(context(0.001, 0.001, 90.0, in), &t1, &partials).ok());
  REQUIRE(pi.evaluate(context(0.001, 0.001, 90.0, in), &t2, &partials).ok());
  CHECK(t1 == t2);
  CHECK(t1 == Approx(0.2 * 10.0));  // integrator still 0: only kp * e
  CHECK(speed[0] == -0.2);
  CHECK(angle[0] == 0.0);
  REQUIRE(pi.evaluate(context(0.001, 0.001, 0.0, in), &t1, &partials).ok());
  CHECK(t1 == 5.0);  // kp * 100 = 20 > max_torque
  CHECK(speed[0] == 0.0);
  // Below the reference the overrunning clutch (min_torque 0) lets go.
  REQUIRE(pi.evaluate(context(0.001, 0.001, 150.0, in), &t1, &partials).ok());
  CHECK(t1 == 0.0);
}

TEST_CASE("speed_pi disabled gives zero torque and resets: re-enabling is bumpless",
          "[plugins][speed_pi]") {
  PluginInstance pi =
      make({{"target_speed", "100"}, {"ramp_rate", "1000"}, {"kp", "0.2"}, {"ki", "2"}});
  std::vector<double> on{1.0}, off{0.0};
  double torque = 0;
  // Build up integrator and reference for a while.
  for (int n = 1; n <= 100; ++n)
    REQUIRE(pi.commit(context(n * 1e-3, 1e-3, 10.0, on)).ok());
  REQUIRE(pi.evaluate(context(0.101, 1e-3, 10.0, on), &torque).ok());
  CHECK(torque > 0.0);
  REQUIRE(pi.evaluate(context(0.101, 1e-3, 10.0, off), &torque).ok());
  CHECK(torque == 0.0);
  // Disabled at 120 rad/s (the engine fired): the reference follows the crank, I resets to 0.
  REQUIRE(pi.commit(context(0.101, 1e-3, 120.0, off)).ok());
  // Enabled again at the same speed with target 100: the reference starts at 120, ramps down
  // by 1000 rad/s^2 * 1 ms = 1 rad/s: T = kp * (119 - 120) < 0, clamped to 0 by the clutch.
  REQUIRE(pi.evaluate(context(0.102, 1e-3, 120.0, on), &torque).ok());
  CHECK(torque == 0.0);
  // Same at a speed below the target: only the ramp step shows, no stored integral.
  REQUIRE(pi.commit(context(0.102, 1e-3, 50.0, off)).ok());
  REQUIRE(pi.evaluate(context(0.103, 1e-3, 50.0, on), &torque).ok());
  CHECK(torque == Approx(0.2 * 1.0));
}

TEST_CASE("speed_pi refuses parameters its schema cannot rule out", "[plugins][speed_pi]") {
  CHECK_THAT(inputErrorOf([] {
               make({{"target_speed", "100"}, {"ramp_rate", "0"}});
             }),
             Contains("plugin ftb.speed_pi (starter): the plugin refused its parameters: "
                      "ramp_rate must be > 0"));
  CHECK_THAT(inputErrorOf([] {
               make({{"target_speed", "100"}, {"max_torque", "5"}, {"min_torque", "5"}});
             }),
             Contains("min_torque must be smaller than max_torque"));
  CHECK_THAT(inputErrorOf([] { make({}); }), Contains("missing required parameter 'target_speed'"));
}
