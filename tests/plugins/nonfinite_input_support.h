// The shipped plugins' rule for values that are not finite: evaluate() and commit() fail with
// FTB_STATUS_ERROR and a message naming the input port (or the crank speed) instead of
// returning NaN or silently reading NaN as 0 (ps_is_on(NaN) is "off"), and leave the committed
// state untouched.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "shipped_plugin_support.h"

namespace ftb::host::test {

/// The message of an evaluate() that must fail with FTB_STATUS_ERROR.
inline std::string evaluateFailure(PluginInstance& inst, const State& s) {
  const size_t n = inst.outputCount();
  std::vector<double> out(n, 0.0), da(n, 0.0), dw(n, 0.0);
  ftb_partials_t p{sizeof(ftb_partials_t), da.data(), dw.data()};
  const PluginStatus st = inst.evaluate(s.context(), out.data(), &p);
  REQUIRE(st.code == FTB_STATUS_ERROR);
  return std::string(st.message);
}

/// The message of a commit() that must fail with FTB_STATUS_ERROR.
inline std::string commitFailure(PluginInstance& inst, const State& s) {
  const PluginStatus st = inst.commit(s.context());
  REQUIRE(st.code == FTB_STATUS_ERROR);
  return std::string(st.message);
}

/// The state after ten committed steps of 1 ms of a single-input block (ftb.filter,
/// ftb.transfer_function) driven by sin(0.3 n), ready for the next step: a history for the
/// failures to leave alone.
inline State primedSignalState(PluginInstance& block) {
  State s;
  s.step_size_s = 1e-3;
  for (int n = 1; n <= 10; ++n) {
    s.time_s = n * 1e-3;
    s.inputs = {std::sin(0.3 * n)};
    step(block, s);
  }
  s.time_s += 1e-3;
  return s;
}

/// Every input port of `inst` at NaN, +inf and -inf in turn (the others as in `good`), and the
/// crank speed at NaN when `reads_crank_speed`: evaluate and commit fail naming the value, and
/// afterwards `good` evaluates exactly as before (no state was advanced by the failures).
inline void requireNonFiniteRefused(PluginInstance& inst, const State& good,
                                    bool reads_crank_speed) {
  const std::vector<double> before = evaluate(inst, good).outputs;
  const ftb_plugin_t& d = *inst.plugin().descriptor;
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  for (uint32_t k = 0; k < d.input_count; ++k) {
    for (double bad : bad_values) {
      INFO("input " << d.inputs[k].name << " = " << bad);
      State s = good;
      s.inputs[k] = bad;
      const std::string want = std::string("input '") + d.inputs[k].name + "' is not finite";
      CHECK_THAT(evaluateFailure(inst, s), Catch::Matchers::Contains(want));
      CHECK_THAT(commitFailure(inst, s), Catch::Matchers::Contains(want));
    }
  }
  if (reads_crank_speed) {
    State s = good;
    s.crank_speed_rad_s = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(evaluateFailure(inst, s), Catch::Matchers::Contains("crank speed is not finite"));
    CHECK_THAT(commitFailure(inst, s), Catch::Matchers::Contains("crank speed is not finite"));
  }
  CHECK(evaluate(inst, good).outputs == before);
}

}  // namespace ftb::host::test
