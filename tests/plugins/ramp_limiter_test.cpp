// ftb.ramp_limiter against the closed form of a rate-limited step response (ramps of slope
// rising_rate / -falling_rate that meet the input), with changing step sizes; the start at the
// input or at `initial`; output limits; state only on commit; refused parameters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shipped_plugin_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& rampLimiter() {
  return shipped("ramp_limiter.so", "ftb.ramp_limiter");
}

// The output is a running sum of rate*h increments: after ~1e3 steps of values ~10 the
// rounding is ~1e3 * 1e-16 * 10; 1e-11 leaves margin and is far below any slope error (a
// missed or doubled step changes y by >= rate*h_min = 2e-3).
constexpr double kSumTol = 1e-11;

State input(double u, double h) {
  State s;
  s.step_size_s = h;
  s.inputs = {u};
  return s;
}

}  // namespace

TEST_CASE(
    "A step through the ramp limiter ramps at rising_rate then falling_rate exactly as "
    "the closed form, whatever the step sizes",
    "[ramp_limiter]") {
  // u = 10 from t0, y0 = 0: y(t) = min(4 t, 10), reaching 10 at t = 2.5 s. At t_a the input
  // drops to -3: y(t) = max(10 - 2 (t - t_a), -3), reaching -3 at t_a + 6.5 s.
  const double rising = 4.0, falling = 2.0;
  PluginInstance lim = make(
      rampLimiter(),
      {{"rising_rate", "4"}, {"falling_rate", "2"}, {"start_at_input", "false"}, {"initial", "0"}});
  const size_t out = outputIndex(lim, "output");
  CHECK(evaluate(lim, input(10.0, 0.0)).outputs[out] == 0.0);  // t0: h = 0, nothing moves
  const double sizes[] = {0.01, 0.037, 0.003, 0.021};
  const double t_a = 3.0;
  double t = 0.0, y_prev = 0.0, t_reached_top = -1.0, t_reached_bottom = -1.0, t_drop = -1.0;
  for (int n = 0; t < 10.5; ++n) {
    const double h = sizes[n % 4];
    const bool second_part = t >= t_a;  // the step starting at t sees the new input
    const double t_start = t;
    t += h;
    const double u = second_part ? -3.0 : 10.0;
    const double y = step(lim, input(u, h)).outputs[out];
    INFO("t = " << t);
    if (!second_part) {
      CHECK(y == Approx(std::min(rising * t, 10.0)).margin(kSumTol));
      if (y < 10.0) CHECK((y - y_prev) / h == Approx(rising).epsilon(1e-9));
      if (y == 10.0 && t_reached_top < 0.0) {
        t_reached_top = t;
        CHECK(t_start < 2.5);  // the step that gets there started before the closed-form time
      }
    } else {
      // t_a is the start of the first step with the new input (the grid passes 3.0 exactly
      // only by chance, so use that step's start).
      if (t_drop < 0.0) t_drop = t_start;
      CHECK(y == Approx(std::max(10.0 - falling * (t - t_drop), -3.0)).margin(kSumTol));
      if (y > -3.0) CHECK((y - y_prev) / h == Approx(-falling).epsilon(1e-9));
      if (y == -3.0 && t_reached_bottom < 0.0) {
        t_reached_bottom = t;
        CHECK(t_start < t_drop + 6.5);
        CHECK(t >= t_drop + 6.5 - kSumTol);
      }
    }
    y_prev = y;
  }
  CHECK(t_reached_top >= 2.5 - kSumTol);
  CHECK(t_reached_bottom > 0.0);
}

TEST_CASE("The ramp limiter starts at the input unless told to start at initial",
          "[ramp_limiter]") {
  PluginInstance at_input = make(rampLimiter(), {{"rising_rate", "1"}, {"falling_rate", "1"}});
  const size_t out = outputIndex(at_input, "output");
  // No ramp from 0 to a signal that is already there: the output is the input at t0 and at
  // the first committed step (the host never commits t0), whatever the first step's input.
  CHECK(evaluate(at_input, input(7.0, 0.0)).outputs[out] == 7.0);
  CHECK(step(at_input, input(7.5, 1e-3)).outputs[out] == 7.5);
  // From then on it is rate limited: a jump to 9 moves by 1 * h.
  CHECK(step(at_input, input(9.0, 0.1)).outputs[out] == Approx(7.6).margin(kSumTol));

  PluginInstance from_initial = make(
      rampLimiter(),
      {{"rising_rate", "1"}, {"falling_rate", "1"}, {"start_at_input", "false"}, {"initial", "2"}});
  CHECK(evaluate(from_initial, input(7.0, 0.0)).outputs[out] == 2.0);
  CHECK(step(from_initial, input(7.0, 0.5)).outputs[out] == Approx(2.5).margin(kSumTol));
}

TEST_CASE("The ramp limiter output stays within its limits and leaves a limit without windup",
          "[ramp_limiter]") {
  // Input 10 with output_max 5, from 0 at 10/s: y = min(10 t, 5). Then input -10 at t_d: the
  // output falls from 5 at once (it holds no value beyond the limit), y = 5 - 10 (t - t_d)
  // down to output_min = -1.
  PluginInstance lim = make(rampLimiter(), {{"rising_rate", "10"},
                                            {"falling_rate", "10"},
                                            {"output_min", "-1"},
                                            {"output_max", "5"},
                                            {"start_at_input", "false"}});
  const size_t out = outputIndex(lim, "output");
  const double h = 0.01;
  for (int n = 1; n <= 100; ++n) {
    const double y = step(lim, input(10.0, h)).outputs[out];
    CHECK(y == Approx(std::min(10.0 * n * h, 5.0)).margin(kSumTol));
  }
  for (int n = 1; n <= 100; ++n) {
    const double y = step(lim, input(-10.0, h)).outputs[out];
    CHECK(y == Approx(std::max(5.0 - 10.0 * n * h, -1.0)).margin(kSumTol));
  }
  // An initial value beyond a limit starts at the limit.
  PluginInstance clamped = make(rampLimiter(), {{"rising_rate", "1"},
                                                {"falling_rate", "1"},
                                                {"output_max", "5"},
                                                {"start_at_input", "false"},
                                                {"initial", "8"}});
  CHECK(evaluate(clamped, input(8.0, 0.0)).outputs[out] == 5.0);
}

TEST_CASE("Ramp limiter evaluates alone never move its output, only commits do", "[ramp_limiter]") {
  auto params = std::vector<std::pair<std::string, std::string>>{
      {"rising_rate", "3"}, {"falling_rate", "5"}, {"start_at_input", "false"}};
  PluginInstance a = make(rampLimiter(), params, "a"), b = make(rampLimiter(), params, "b");
  const size_t out = outputIndex(a, "output");
  for (int n = 1; n <= 50; ++n) {
    const double u = 2.0 * std::sin(0.3 * n);
    for (double trial : {-40.0, 40.0, 0.0})
      evaluate(a, input(trial, 0.02 * (1 + n % 3)));
    // The same evaluate twice gives the same output (pure)...
    CHECK(evaluate(a, input(u, 0.02)).outputs[out] == evaluate(a, input(u, 0.02)).outputs[out]);
    // ...and after the trial evaluates A equals B, which saw only the converged state.
    CHECK(step(a, input(u, 0.02)).outputs[out] == step(b, input(u, 0.02)).outputs[out]);
  }
}

TEST_CASE("The ramp limiter refuses rates that are not positive and crossed limits, naming them",
          "[ramp_limiter]") {
  CHECK_THAT(refusalOf(rampLimiter(), {{"rising_rate", "0"}, {"falling_rate", "1"}}),
             Contains("rising_rate"));
  CHECK_THAT(refusalOf(rampLimiter(), {{"rising_rate", "1"}, {"falling_rate", "0"}}),
             Contains("falling_rate"));
  CHECK_THAT(refusalOf(rampLimiter(), {{"rising_rate", "1"}, {"falling_rate", "-2"}}),
             Contains("falling_rate"));
  CHECK_THAT(refusalOf(rampLimiter(), {{"falling_rate", "1"}}), Contains("rising_rate"));
  CHECK_THAT(
      refusalOf(
          rampLimiter(),
          {{"rising_rate", "1"}, {"falling_rate", "1"}, {"output_min", "3"}, {"output_max", "2"}}),
      Contains("output_min") && Contains("output_max"));
}

TEST_CASE("The ramp limiter takes its rates with a unit, converted to SI per second",
          "[ramp_limiter]") {
  // A speed setpoint ramp written as an engine engineer writes it: 2500 rpm/s up, 600 rpm/s
  // down, i.e. 2500*2pi/60 and 600*2pi/60 rad/s^2. The rates are generic (FTB_UNIT_ANY) like
  // the signal; a rate in an unknown unit would be refused before anything runs.
  PluginInstance lim = make(
      rampLimiter(),
      {{"rising_rate", "2500 rpm/s"}, {"falling_rate", "600 rpm/s"}, {"start_at_input", "false"}});
  const size_t out = outputIndex(lim, "output");
  const double rpm = M_PI / 30.0, h = 1e-3;
  // One unit conversion, a product and a sum per step: a few ulps, 1e-12 relative is ample and
  // far below a wrong factor (2 pi / 60 missing is a factor 10).
  CHECK(step(lim, input(1e4, h)).outputs[out] == Approx(2500.0 * rpm * h).epsilon(1e-12));
  CHECK(step(lim, input(-1e4, h)).outputs[out] ==
        Approx((2500.0 - 600.0) * rpm * h).epsilon(1e-12));
  CHECK_THAT(refusalOf(rampLimiter(), {{"rising_rate", "3 parsecs"}, {"falling_rate", "1"}}),
             Contains("rising_rate"));
}

TEST_CASE("The ramp limiter refuses a non-finite input and keeps its committed output",
          "[ramp_limiter]") {
  PluginInstance lim = make(
      rampLimiter(), {{"rising_rate", "1"}, {"falling_rate", "1"}, {"start_at_input", "false"}});
  double out[1] = {0.0};
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    INFO("input " << bad);
    const State s = input(bad, 0.1);
    PluginStatus st = lim.evaluate(s.context(), out, nullptr);
    CHECK(st.code == FTB_STATUS_ERROR);
    CHECK_THAT(std::string(st.message), Contains("input") && Contains("not finite"));
    st = lim.commit(s.context());
    CHECK(st.code == FTB_STATUS_ERROR);
  }
  // Nothing was committed: the output ramps from its initial 0 as if the bad steps never were.
  CHECK(step(lim, input(5.0, 0.1)).outputs[0] == Approx(0.1).margin(kSumTol));
}
