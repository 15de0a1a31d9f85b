// ftb.rev_limiter against its law written out by hand: the hysteresis sequence (cut on the step
// after the committed crossing, back on below limit - hysteresis, holds in between), the latch
// advancing only on commit, the enable input, the crossing time on a speed ramp with changing
// step sizes, and refused parameters.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "shipped_plugin_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& revLimiter() {
  return shipped("rev_limiter.so", "ftb.rev_limiter");
}

State at(double speed_rad_s, double h = 1e-4, double enable = 1.0) {
  State s;
  s.step_size_s = h;
  s.crank_speed_rad_s = speed_rad_s;
  s.inputs = {enable};
  return s;
}

}  // namespace

TEST_CASE(
    "The rev limiter cuts on the step after a committed crossing of the limit and resumes "
    "below limit minus hysteresis",
    "[rev_limiter]") {
  PluginInstance lim = make(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "100"}});
  const size_t ign = outputIndex(lim, "ignition");
  // Speed of each converged step and the ignition that step must see: the latch committed at
  // the end of the step before. The boundaries are strict: exactly 1000 does not cut, exactly
  // 900 does not resume.
  struct Row {
    double speed, ignition;
  };
  const std::vector<Row> rows = {
      {900.0, 1},   // below the limit: on
      {1000.0, 1},  // at the limit: not above, stays on
      {1001.0, 1},  // above: this step still sees "on", the commit cuts
      {1200.0, 0},  // cut
      {950.0, 0},   // in the band: holds cut
      {901.0, 0},   //
      {900.0, 0},   // at limit - hysteresis: not below, holds
      {899.0, 0},   // below: this step still sees "cut", the commit resumes
      {950.0, 1},   // in the band: holds on
      {1000.0, 1},  //
      {1000.5, 1},  // above again: commit cuts
      {500.0, 0},   // far below: commit resumes
      {500.0, 1},
  };
  State t0 = at(900.0, 0.0);
  CHECK(evaluate(lim, t0).outputs[ign] == 1.0);  // starts with the ignition on
  for (size_t k = 0; k < rows.size(); ++k) {
    INFO("step " << k << " at " << rows[k].speed << " rad/s");
    CHECK(step(lim, at(rows[k].speed)).outputs[ign] == rows[k].ignition);
  }
}

TEST_CASE("The rev limiter latch changes only on commit, never on evaluates alone",
          "[rev_limiter]") {
  PluginInstance lim = make(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "100"}});
  const size_t ign = outputIndex(lim, "ignition");
  // Newton iterates far above the limit: the output is the committed "on" throughout.
  for (int k = 0; k < 20; ++k)
    CHECK(evaluate(lim, at(1500.0 + k)).outputs[ign] == 1.0);
  REQUIRE(lim.commit(at(1500.0).context()).ok());
  // Iterates far below the resume speed: still the committed "cut".
  for (int k = 0; k < 20; ++k)
    CHECK(evaluate(lim, at(10.0 * k)).outputs[ign] == 0.0);
  // A converged step inside the band keeps the cut although iterates were below it.
  REQUIRE(lim.commit(at(950.0).context()).ok());
  CHECK(evaluate(lim, at(0.0)).outputs[ign] == 0.0);
  REQUIRE(lim.commit(at(0.0).context()).ok());
  CHECK(evaluate(lim, at(2000.0)).outputs[ign] == 1.0);
}

TEST_CASE("A disabled rev limiter keeps the ignition on and re-engages from the on state",
          "[rev_limiter]") {
  PluginInstance lim = make(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "100"}});
  const size_t ign = outputIndex(lim, "ignition");
  const size_t en = inputIndex(lim, "enable");
  CHECK(lim.plugin().descriptor->inputs[en].default_value == 1.0);  // active unless told
  step(lim, at(1200.0));
  CHECK(evaluate(lim, at(1200.0)).outputs[ign] == 0.0);
  // Disabling shows at once (no latch involved) and its commit resets the latch to on.
  CHECK(step(lim, at(1200.0, 1e-4, 0.0)).outputs[ign] == 1.0);
  CHECK(step(lim, at(1300.0, 1e-4, 0.0)).outputs[ign] == 1.0);
  // Re-enabled above the limit: on for this step, cut from the next one.
  CHECK(step(lim, at(1200.0)).outputs[ign] == 1.0);
  CHECK(step(lim, at(1200.0)).outputs[ign] == 0.0);
}

TEST_CASE(
    "On a speed ramp with changing steps the cut and the resume follow the crossing times "
    "of the closed form by one step",
    "[rev_limiter]") {
  // 14500 rpm limit, 200 rpm hysteresis; the speed rises at alpha, then falls at -alpha:
  // omega(t) = omega0 + alpha*t up to t_top, then mirrored. Crossing times in closed form:
  // t_cut = (limit - omega0)/alpha, t_on = t_top + (omega_top - (limit - hyst))/alpha.
  const double rpm = M_PI / 30.0;
  const double limit = 14500.0 * rpm, hyst = 200.0 * rpm;
  PluginInstance lim = make(
      revLimiter(), {{"limit_speed", std::to_string(limit)}, {"hysteresis", std::to_string(hyst)}});
  const size_t ign = outputIndex(lim, "ignition");
  const double omega0 = 14000.0 * rpm, alpha = 2000.0, t_top = 0.1;
  auto omega = [&](double t) {
    return t < t_top ? omega0 + alpha * t : omega0 + alpha * (2.0 * t_top - t);
  };
  const double omega_top = omega(t_top);
  const double t_cut = (limit - omega0) / alpha;
  const double t_on = t_top + (omega_top - (limit - hyst)) / alpha;
  REQUIRE(t_cut < t_top);
  REQUIRE(t_on < 2.0 * t_top);
  // Steps cycling through three sizes, as after step cuts and phase step changes.
  const double sizes[] = {1e-4, 3.7e-4, 0.6e-4};
  double t = 0.0, prev_t = 0.0, seen_cut = -1.0, seen_on = -1.0, last_cut_commit = -1.0;
  double ign_prev = 1.0;
  evaluate(lim, at(omega(0.0), 0.0));
  for (int n = 0; t < 2.0 * t_top; ++n) {
    const double h = sizes[n % 3];
    prev_t = t;
    t += h;
    const double out = step(lim, at(omega(t), h)).outputs[ign];
    if (out == 0.0 && ign_prev == 1.0) seen_cut = t, last_cut_commit = prev_t;
    if (out == 1.0 && ign_prev == 0.0) seen_on = t;
    ign_prev = out;
  }
  REQUIRE(seen_cut > 0.0);
  REQUIRE(seen_on > seen_cut);
  // The cut is committed at the first step end past t_cut and seen by the next step, so it
  // shows within two of the largest steps after the crossing, and never before it.
  const double h_max = 3.7e-4;
  CHECK(last_cut_commit > t_cut);
  CHECK(seen_cut - t_cut <= 2.0 * h_max);
  CHECK(seen_on > t_on);
  CHECK(seen_on - t_on <= 2.0 * h_max);
}

TEST_CASE("The rev limiter refuses a hysteresis outside 0 to limit_speed and names it",
          "[rev_limiter]") {
  CHECK_THAT(refusalOf(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "1000"}}),
             Contains("hysteresis"));
  CHECK_THAT(refusalOf(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "2500"}}),
             Contains("hysteresis") && Contains("limit_speed"));
  CHECK_THAT(refusalOf(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "-1"}}),
             Contains("hysteresis"));
  CHECK_THAT(refusalOf(revLimiter(), {{"limit_speed", "0"}}), Contains("limit_speed"));
  CHECK_THAT(refusalOf(revLimiter(), {}), Contains("limit_speed"));
  // The default hysteresis (200 rpm) is below a plausible limit: accepted.
  PluginInstance ok = make(revLimiter(), {{"limit_speed", "1518.4"}});
  CHECK(evaluate(ok, at(0.0, 0.0)).outputs[outputIndex(ok, "ignition")] == 1.0);
}

TEST_CASE("The rev limiter refuses a non-finite enable or crank speed instead of reading it as off",
          "[rev_limiter]") {
  PluginInstance lim = make(revLimiter(), {{"limit_speed", "1000"}});
  double out[1] = {0.0};
  // A NaN enable read as a switch is 0, "limiter off": the engine would overspeed unnoticed.
  const State nan_enable = at(1200.0, 1e-4, std::nan(""));
  PluginStatus st = lim.evaluate(nan_enable.context(), out, nullptr);
  CHECK(st.code == FTB_STATUS_ERROR);
  CHECK_THAT(std::string(st.message), Contains("enable") && Contains("not finite"));
  st = lim.commit(nan_enable.context());
  CHECK(st.code == FTB_STATUS_ERROR);
  CHECK_THAT(std::string(st.message), Contains("enable"));
  const State nan_speed = at(std::nan(""));
  st = lim.commit(nan_speed.context());
  CHECK(st.code == FTB_STATUS_ERROR);
  CHECK_THAT(std::string(st.message), Contains("crank speed"));
  // The refused commits changed nothing: above the limit the cut comes one step later, as ever.
  CHECK(step(lim, at(1200.0)).outputs[0] == 1.0);
  CHECK(step(lim, at(1200.0)).outputs[0] == 0.0);
}

TEST_CASE("The rev limiter limits the crank speed magnitude, also with the crank turning backwards",
          "[rev_limiter]") {
  // The same hysteresis sequence as forwards, mirrored: |omega| against 1000 and 900 rad/s.
  PluginInstance lim = make(revLimiter(), {{"limit_speed", "1000"}, {"hysteresis", "100"}});
  const size_t ign = outputIndex(lim, "ignition");
  const double speeds[] = {-900.0, -1001.0, -1200.0, -950.0, -899.0, -500.0};
  const double expected[] = {1, 1, 0, 0, 0, 1};
  for (size_t k = 0; k < 6; ++k) {
    INFO("step " << k << " at " << speeds[k] << " rad/s");
    CHECK(step(lim, at(speeds[k])).outputs[ign] == expected[k]);
  }
}
