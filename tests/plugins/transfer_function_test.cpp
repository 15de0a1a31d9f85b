// ftb.transfer_function against closed forms (a damped oscillator, a biproper lead, an
// integrator, an eighth-order chain of equal poles), against ftb.filter as a second
// implementation of the same rational functions, across a step-size change, and at steps far
// beyond its time constants.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "nonfinite_input_support.h"
#include "signal_run_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& tfPlugin() {
  return shipped("transfer_function.so", "ftb.transfer_function");
}

std::string list(const std::vector<double>& c) {
  std::string s = "[";
  char buf[40];
  for (size_t k = 0; k < c.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", c[k]);
    s += (k ? ", " : "") + std::string(buf);
  }
  return s + "]";
}

PluginInstance makeTf(const std::vector<double>& num, const std::vector<double>& den) {
  return make(tfPlugin(), {{"numerator", list(num)}, {"denominator", list(den)}}, "tf");
}

// Largest |y - exact(t - t_step)| from the second sample on, for a unit step that the
// trapezoidal rule sees as a ramp over the first step [t1, t2]: to O(h^2) a step at t1 + h/2.
double worstStepDeviation(const SignalRun& r, double t_step,
                          const std::function<double(double)>& exact) {
  double worst = 0.0;
  for (size_t k = 1; k < r.t.size(); ++k)
    worst = std::max(worst, std::abs(r.y[k] - exact(r.t[k] - t_step)));
  return worst;
}

// Unit step of 1 / (s^2 + 2 z w s + w^2).
double oscillatorStep(double w, double z, double t) {
  const double wd = w * std::sqrt(1.0 - z * z);
  return (1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z * w / wd * std::sin(wd * t))) /
         (w * w);
}

constexpr double kTwoPi = 6.283185307179586;

}  // namespace

TEST_CASE("transfer_function step response of a damped oscillator follows the closed form",
          "[plugins][transfer_function]") {
  const double w = kTwoPi * 10.0, z = 0.2, h = 1.0 / (w * 200.0);
  PluginInstance tf = makeTf({1.0}, {1.0, 2 * z * w, w * w});
  const SignalRun r = runSignal(
      tf, [h](double t) { return t > 1.5 * h ? 1.0 : 0.0; }, 4000, h);
  CHECK(r.y[0] == 0.0);  // steady state at the first input
  const double worst =
      worstStepDeviation(r, 1.5 * h, [&](double t) { return oscillatorStep(w, z, t); });
  // Tustin's global error for this lightly damped response is a phase drift of about
  // (w h)^2/12 = 2.1e-6 per radian of w t, times the oscillation amplitude (~0.5 of 1/w^2) over
  // the first few periods: measured 3.9e-6 of the final value 1/w^2. 1.5e-5 is a margin of 4;
  // a 1 % error in w (2 % in the final value) is far outside.
  constexpr double kTol = 1.5e-5;
  INFO("largest deviation " << worst * w * w << " of 1/w^2");
  CHECK(worst < kTol / (w * w));
}

TEST_CASE(
    "transfer_function with a proper numerator, an integrator and order 8 matches closed forms",
    "[plugins][transfer_function]") {
  const double h = 1e-3;
  const auto unit_step = [h](double t) { return t > 1.5 * h ? 1.0 : 0.0; };
  // Biproper lead (s + 2)/(s + 1): step response 2 - exp(-t) (the direct term jumps to 1).
  {
    PluginInstance tf = makeTf({1.0, 2.0}, {1.0, 1.0});
    const SignalRun r = runSignal(tf, unit_step, 5000, h);
    CHECK(r.y[0] == 0.0);
    // O(h^2)/12 ~ 1e-7; measured 4e-8.
    CHECK(worstStepDeviation(r, 1.5 * h, [](double t) { return 2.0 - std::exp(-t); }) < 2e-7);
  }
  // Leading zeros of the numerator are dropped: [0, 0, 3] / [2, 0] = 1.5 / s, an integrator,
  // starts at rest and integrates piecewise-linear input exactly (trapezoidal rule).
  {
    PluginInstance tf = makeTf({0.0, 0.0, 3.0}, {2.0, 0.0});
    const SignalRun r = runSignal(
        tf, [](double t) { return 1.0 + 4.0 * t; }, 500, h);
    for (size_t k = 0; k < r.t.size(); ++k) {
      const double t = r.t[k], t1 = r.t[0];
      CHECK(r.y[k] == Approx(1.5 * ((t - t1) + 2.0 * (t * t - t1 * t1))).margin(1e-12));
    }
  }
  // Eighth order, 1/(s + 1)^8 (binomial coefficients): step response
  // 1 - exp(-t) sum_{k<8} t^k/k!.
  {
    PluginInstance tf = makeTf({1.0}, {1, 8, 28, 56, 70, 56, 28, 8, 1});
    const SignalRun r = runSignal(tf, unit_step, 20000, h);
    const double worst = worstStepDeviation(r, 1.5 * h, [](double t) {
      double term = 1.0, sum = 0.0;
      for (int k = 0; k < 8; ++k) {
        sum += term;
        term *= t / (k + 1);
      }
      return 1.0 - std::exp(-t) * sum;
    });
    // Eight cascaded trapezoidal errors of h^2/12 each on a response of unit rates: measured
    // 1.25e-8 at h = 1e-3; 5e-8 is a margin of 4. A missing pole (order 7) is off by 0.1.
    INFO("largest deviation " << worst);
    CHECK(worst < 5e-8);
  }
}

TEST_CASE("transfer_function reproduces ftb.filter for the same rational functions of s",
          "[plugins][transfer_function]") {
  // ftb.filter pre-warps its cut-off: with plain Tustin the same discrete filter is the
  // rational function at the analogue frequency w' = (2/h) tan(w_c h/2). Two realisations
  // (the filter's physical state, the canonical form here) of one discrete system: they agree
  // to rounding.
  const double fc = 30.0, h = 1e-3, zeta = 0.4;
  const double wp = 2.0 / h * std::tan(0.5 * kTwoPi * fc * h);
  struct Case {
    const char* type;
    std::vector<double> num, den;
  };
  const std::vector<Case> cases = {
      {"lowpass1", {wp}, {1.0, wp}},
      {"highpass1", {1.0, 0.0}, {1.0, wp}},
      {"lowpass2", {wp * wp}, {1.0, 2 * zeta * wp, wp * wp}},
      {"highpass2", {1.0, 0.0, 0.0}, {1.0, 2 * zeta * wp, wp * wp}},
  };
  // An input with a non-zero start (tests both initial steady states), a step and two tones.
  auto u = [](double t) {
    return 0.7 + (t > 0.05 ? 1.0 : 0.0) + std::sin(kTwoPi * 7.0 * t) +
           0.3 * std::sin(kTwoPi * 90.0 * t);
  };
  for (const Case& c : cases) {
    INFO("type " << c.type);
    PluginInstance filter = make(shipped("filter.so", "ftb.filter"),
                                 {{"type", c.type},
                                  {"cutoff_frequency", std::to_string(fc)},
                                  {"damping_ratio", std::to_string(zeta)}},
                                 "filter");
    PluginInstance tf = makeTf(c.num, c.den);
    const SignalRun a = runSignal(filter, u, 1000, h), b = runSignal(tf, u, 1000, h);
    double worst = 0.0;
    for (size_t k = 0; k < a.y.size(); ++k)
      worst = std::max(worst, std::abs(a.y[k] - b.y[k]));
    INFO("largest difference " << worst);
    // Signals of order 1 through 1000 stable steps: rounding only (measured 3.1e-15).
    CHECK(worst < 1e-13);
  }
}

TEST_CASE(
    "transfer_function survives step-size changes and keeps following the continuous response",
    "[plugins][transfer_function]") {
  const double w = kTwoPi * 5.0, z = 0.3;
  const double h1 = 1.0 / (w * 400.0), h2 = 1.0 / (w * 80.0), h3 = 1.0 / (w * 1000.0);
  PluginInstance tf = makeTf({w * w}, {1.0, 2 * z * w, w * w});
  // 0.5 periods fine, 1.5 periods coarse, then very fine: the change points sit in the
  // steepest part of the oscillation.
  const long n1 = 200, n2 = n1 + 120, n3 = n2 + 3000;
  const SignalRun r = runSignal(
      tf, [h1](double t) { return t > 1.5 * h1 ? 1.0 : 0.0; }, n3,
      [&](long n) { return n <= n1   ? h1
                           : n <= n2 ? h2
                                     : h3; });
  const double worst =
      worstStepDeviation(r, 1.5 * h1, [&](double t) { return w * w * oscillatorStep(w, z, t); });
  // The coarse phase dominates: (w h2)^2/12 = 1.3e-5 per radian of w t, over ~1.5 periods of
  // a decaying oscillation: measured 8.1e-6. 3e-5 is a margin of 4; a state re-initialised or
  // rescaled at a change would be off by the overshoot (0.37).
  constexpr double kTol = 3e-5;
  INFO("largest deviation " << worst);
  CHECK(worst < kTol);
}

TEST_CASE("transfer_function stays bounded and settles at steps a hundred times its time constants",
          "[plugins][transfer_function]") {
  const double w = kTwoPi * 10.0, z = 0.2, h = 100.0 / w;
  PluginInstance tf = makeTf({w * w}, {1.0, 2 * z * w, w * w});
  const SignalRun r = runSignal(
      tf, [h](double t) { return t > 1.5 * h ? 1.0 : 0.0; }, 2000, h);
  double peak = 0.0;
  for (double y : r.y)
    peak = std::max(peak, std::abs(y));
  // Tustin maps the poles to z = (1 + h s/2)/(1 - h s/2): here h s/2 = -10 +- 49j, |z| = 0.992
  // (continuous poles at 100x the step are nearly on the unit circle, Tustin is A- but not
  // L-stable). The step response oscillates around 1 within the first jump (measured peak
  // 1.016) and decays like 0.992^n: 1e-7 after 2000 steps. Explicit Euler would grow like
  // (w h)^n = 100^n.
  INFO("peak " << peak << ", last " << r.y.back());
  CHECK(peak < 2.0);
  CHECK(std::abs(r.y[2] - 1.0) > 1e-3);  // it did oscillate
  CHECK(std::abs(r.y.back() - 1.0) < 1e-5);
}

TEST_CASE(
    "transfer_function refuses improper, zero-leading and too high orders naming the parameter",
    "[plugins][transfer_function]") {
  CHECK_THAT(refusalOf(tfPlugin(), {{"numerator", "[1, 0, 0]"}, {"denominator", "[1, 1]"}}),
             Contains("numerator of degree 2 over a denominator of degree 1: H(s) must be proper"));
  CHECK_THAT(refusalOf(tfPlugin(), {{"numerator", "[1]"}, {"denominator", "[0, 1, 1]"}}),
             Contains("denominator: the leading coefficient"));
  CHECK_THAT(refusalOf(tfPlugin(),
                       {{"numerator", "[1]"}, {"denominator", "[1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"}}),
             Contains("denominator") && Contains("expected between 1 and 9 numbers, got 10"));
  CHECK_THAT(refusalOf(tfPlugin(), {{"numerator", "[1]"}}),
             Contains("missing required parameter 'denominator'"));
  CHECK_THAT(refusalOf(tfPlugin(), {{"numerator", "[]"}, {"denominator", "[1]"}}),
             Contains("numerator"));
}

TEST_CASE("transfer_function fails naming a non-finite input instead of returning NaN",
          "[plugins][transfer_function]") {
  PluginInstance tf = makeTf({1.0, 2.0}, {1.0, 3.0, 100.0});
  requireNonFiniteRefused(tf, primedSignalState(tf), false);
}
