// ftb.gain_sum against its closed form y = clamp(offset + sum g_k in_k + speed_gain omega), the
// speed partial against a central difference of the outputs, gains of a short list, output
// limits, statelessness and refused parameters.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "shipped_plugin_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& gainSum() {
  return shipped("gain_sum.so", "ftb.gain_sum");
}

// A sum of five products of O(1e3) values in double: rounding ~1e3 * 1e-16; 1e-12 relative
// leaves a margin and catches any wrong gain (a wrong term changes y by >= 1e-3 relative).
constexpr double kRelTol = 1e-12;

State state(std::vector<double> in, double speed_rad_s = 0.0) {
  State s;
  s.step_size_s = 1e-4;
  s.crank_speed_rad_s = speed_rad_s;
  s.inputs = std::move(in);
  return s;
}

}  // namespace

TEST_CASE("The gain sum equals offset plus gains times inputs plus speed gain times speed",
          "[gain_sum]") {
  PluginInstance sum = make(
      gainSum(), {{"gains", "[2, -0.5, 0.25, 3]"}, {"offset", "1.5"}, {"speed_gain", "-0.01"}});
  const size_t out = outputIndex(sum, "output");
  REQUIRE(sum.inputCount() == 4);
  const std::vector<std::vector<double>> cases = {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0},
                                                  {0, 0, 1, 0}, {0, 0, 0, 1}, {3.5, -20, 1e3, -7}};
  for (const auto& in : cases) {
    for (double omega : {0.0, 1518.4, -250.0}) {
      INFO("inputs " << in[0] << ", " << in[1] << ", " << in[2] << ", " << in[3] << ", omega "
                     << omega);
      const double expected =
          1.5 + 2.0 * in[0] - 0.5 * in[1] + 0.25 * in[2] + 3.0 * in[3] - 0.01 * omega;
      const Evaluation e = evaluate(sum, state(in, omega));
      CHECK(e.outputs[out] == Approx(expected).epsilon(kRelTol).margin(1e-13));
      CHECK(e.d_dspeed[out] == -0.01);
      CHECK(e.d_dangle[out] == 0.0);
    }
  }
}

TEST_CASE("Gain sum inputs past a short gains list take gain 1 and the default is a plain sum",
          "[gain_sum]") {
  PluginInstance short_list = make(gainSum(), {{"gains", "[2]"}});
  PluginInstance plain = make(gainSum(), {});
  const std::vector<double> in = {1.0, 10.0, 100.0, 1000.0};
  CHECK(evaluate(short_list, state(in)).outputs[0] == 2.0 + 10.0 + 100.0 + 1000.0);
  CHECK(evaluate(plain, state(in)).outputs[0] == 1111.0);
  // Unwired inputs read their default 0 and add nothing.
  const ftb_plugin_t& d = *plain.plugin().descriptor;
  for (uint32_t k = 0; k < d.input_count; ++k)
    CHECK(d.inputs[k].default_value == 0.0);
}

TEST_CASE("The gain sum speed partial matches a central difference and vanishes at a limit",
          "[gain_sum]") {
  // A viscous friction torque -c*omega with c = 0.02 N*m*s/rad, limited to [-20, 5] N*m.
  PluginInstance friction = make(gainSum(), {{"gains", "[0, 0, 0, 0]"},
                                             {"speed_gain", "-0.02"},
                                             {"output_min", "-20"},
                                             {"output_max", "5"}});
  // The output is affine in omega between the limits, so the central difference is exact up
  // to rounding of y ~ 20 over 2*d = 2: 1e-13 absolute is ample.
  constexpr double kFdTol = 1e-13;
  constexpr double d = 1.0;
  for (double omega : {-100.0, 0.0, 300.0, 900.0}) {
    const Evaluation e = evaluate(friction, state({0, 0, 0, 0}, omega));
    const double fd = (evaluate(friction, state({0, 0, 0, 0}, omega + d)).outputs[0] -
                       evaluate(friction, state({0, 0, 0, 0}, omega - d)).outputs[0]) /
                      (2.0 * d);
    INFO("omega " << omega);
    CHECK(e.outputs[0] == Approx(-0.02 * omega).margin(kFdTol));
    CHECK(e.d_dspeed[0] == Approx(fd).margin(kFdTol));
  }
  // Beyond the limits (omega > 1000 and omega < -250): clamped, no speed derivative.
  for (double omega : {1500.0, -400.0}) {
    const Evaluation e = evaluate(friction, state({0, 0, 0, 0}, omega));
    CHECK(e.outputs[0] == (omega > 0.0 ? -20.0 : 5.0));
    CHECK(e.d_dspeed[0] == 0.0);
  }
}

TEST_CASE("The gain sum keeps no state across evaluates and commits", "[gain_sum]") {
  PluginInstance sum = make(gainSum(), {{"gains", "[1, 2, 3, 4]"}});
  CHECK(sum.plugin().descriptor->commit == nullptr);
  const State s = state({1, 1, 1, 1});
  const double first = evaluate(sum, s).outputs[0];
  for (int k = 0; k < 5; ++k)
    step(sum, state({k * 3.0, -k * 1.0, 0.5, 9.0}, k * 100.0));
  CHECK(evaluate(sum, s).outputs[0] == first);
  CHECK(first == 10.0);
}

TEST_CASE(
    "The gain sum refuses crossed output limits and a gains list of the wrong length, "
    "naming them",
    "[gain_sum]") {
  CHECK_THAT(refusalOf(gainSum(), {{"output_min", "1"}, {"output_max", "0"}}),
             Contains("output_min") && Contains("output_max"));
  CHECK_THAT(refusalOf(gainSum(), {{"gains", "[1, 2, 3, 4, 5]"}}), Contains("gains"));
  CHECK_THAT(refusalOf(gainSum(), {{"gains", "[]"}}), Contains("gains"));
}

TEST_CASE("The gain sum refuses a non-finite input or crank speed instead of clamping it",
          "[gain_sum]") {
  // Default limits +-1e30: an infinite input came out as the finite 1e30, which no check of
  // the outputs catches.
  PluginInstance sum = make(gainSum(), {});
  double out[1] = {0.0};
  for (size_t port = 0; port < 4; ++port) {
    for (double bad : {HUGE_VAL, std::nan("")}) {
      std::vector<double> in = {1, 2, 3, 4};
      in[port] = bad;
      const std::string name = sum.plugin().descriptor->inputs[port].name;
      INFO(name << " = " << bad);
      const State s = state(in);
      const PluginStatus st = sum.evaluate(s.context(), out, nullptr);
      CHECK(st.code == FTB_STATUS_ERROR);
      CHECK_THAT(std::string(st.message), Contains("'" + name + "'") && Contains("not finite"));
    }
  }
  const State s = state({0, 0, 0, 0}, -HUGE_VAL);
  const PluginStatus st = sum.evaluate(s.context(), out, nullptr);
  CHECK(st.code == FTB_STATUS_ERROR);
  CHECK_THAT(std::string(st.message), Contains("crank speed"));
}
