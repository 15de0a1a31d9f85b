// ftb.switch: truth tables of the logic operations, select, the comparators' hysteresis
// sequences (latched on commit) against a second implementation of a Schmitt trigger written
// here, the evaluate/commit protocol for every operation, and refused parameters.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "shipped_plugin_support.h"

using namespace ftb::host;
using namespace ftb::host::test;
using Catch::Matchers::Contains;

namespace {

const Plugin& switchPlugin() {
  return shipped("switch.so", "ftb.switch");
}

State inputs(double a, double b, double c = 0.0, double h = 1e-3) {
  State s;
  s.step_size_s = h;
  s.inputs = {a, b, c};
  return s;
}

double outputOf(PluginInstance& inst, const State& s) {
  return evaluate(inst, s).outputs[outputIndex(inst, "output")];
}

// A comparator with hysteresis written independently of the plugin: the state at the end of
// each step from the converged inputs, the output of a step = the state before it.
struct Schmitt {
  bool greater;
  double threshold, hysteresis;
  bool state = false;
  double output() const { return state ? 1.0 : 0.0; }
  void commit(double a, double b) {
    const double on_edge = b + threshold;
    const double off_edge = greater ? on_edge - hysteresis : on_edge + hysteresis;
    const bool beyond_on = greater ? a > on_edge : a < on_edge;
    const bool beyond_off = greater ? a < off_edge : a > off_edge;
    if (beyond_on) state = true;
    if (beyond_off) state = false;
  }
};

}  // namespace

TEST_CASE("The switch logic operations follow their truth tables within the same step",
          "[switch]") {
  PluginInstance and_op = make(switchPlugin(), {{"operation", "and"}});
  PluginInstance or_op = make(switchPlugin(), {{"operation", "or"}});
  PluginInstance xor_op = make(switchPlugin(), {{"operation", "xor"}});
  PluginInstance not_op = make(switchPlugin(), {{"operation", "not"}});
  // Levels just below and at the switching level 0.5, and plain 0/1.
  const std::vector<std::pair<double, bool>> levels = {{0.0, false}, {0.49, false}, {0.5, true},
                                                       {1.0, true},  {-3.0, false}, {7.0, true}};
  for (const auto& [a, a_on] : levels) {
    CHECK(outputOf(not_op, inputs(a, 0.0)) == (a_on ? 0.0 : 1.0));
    for (const auto& [b, b_on] : levels) {
      INFO("a = " << a << ", b = " << b);
      CHECK(outputOf(and_op, inputs(a, b)) == ((a_on && b_on) ? 1.0 : 0.0));
      CHECK(outputOf(or_op, inputs(a, b)) == ((a_on || b_on) ? 1.0 : 0.0));
      CHECK(outputOf(xor_op, inputs(a, b)) == ((a_on != b_on) ? 1.0 : 0.0));
      // Stateless: a commit changes nothing, the next evaluate of other inputs is immediate.
      step(and_op, inputs(1.0 - a, b));
    }
  }
}

TEST_CASE("The switch select passes a while c is on and b while it is off", "[switch]") {
  PluginInstance sel = make(switchPlugin(), {{"operation", "select"}});
  CHECK(outputOf(sel, inputs(3.25, -7.5, 1.0)) == 3.25);
  CHECK(outputOf(sel, inputs(3.25, -7.5, 0.5)) == 3.25);
  CHECK(outputOf(sel, inputs(3.25, -7.5, 0.49)) == -7.5);
  CHECK(outputOf(sel, inputs(3.25, -7.5, 0.0)) == -7.5);
  CHECK(outputOf(sel, inputs(1e9, 2e-9, 0.0)) == 2e-9);
}

TEST_CASE(
    "The greater comparator turns on above the threshold on the next step and off below "
    "threshold minus hysteresis",
    "[switch]") {
  PluginInstance cmp =
      make(switchPlugin(), {{"operation", "greater"}, {"threshold", "10"}, {"hysteresis", "2"}});
  struct Row {
    double a, expected;
  };
  // Expected output of each step: the latch committed at the end of the step before.
  const std::vector<Row> rows = {
      {9.0, 0},  {10.0, 0}, {10.1, 0},  // crosses above 10: committed now, seen next
      {9.0, 1},                         // in the band [8, 10]: holds on
      {8.0, 1},                         // exactly T - hysteresis: holds
      {7.9, 1},                         // below 8: commit turns off
      {9.9, 0},  {10.0, 0},             // in the band: holds off
      {11.0, 0}, {0.0, 1},  {0.0, 0},
  };
  CHECK(outputOf(cmp, inputs(100.0, 0.0, 0.0, 0.0)) == 0.0);  // t0: initial = off
  for (size_t k = 0; k < rows.size(); ++k) {
    INFO("step " << k << ", a = " << rows[k].a);
    CHECK(step(cmp, inputs(rows[k].a, 0.0)).outputs[0] == rows[k].expected);
  }
}

TEST_CASE(
    "The less comparator turns on below b plus threshold on the next step and off above "
    "it plus hysteresis",
    "[switch]") {
  // b wired: the threshold is b + 1 = 4 with b = 3.
  PluginInstance cmp =
      make(switchPlugin(),
           {{"operation", "less"}, {"threshold", "1"}, {"hysteresis", "0.5"}, {"initial", "true"}});
  struct Row {
    double a, expected;
  };
  const std::vector<Row> rows = {
      {3.0, 1},  // initial on, a < 4 keeps it
      {4.4, 1},  // in the band (4, 4.5]: holds
      {4.5, 1},  // exactly T + hysteresis: holds
      {4.6, 1},  // above: commit turns off
      {4.2, 0},  // band: holds off
      {4.0, 0},  // exactly T: holds off
      {3.9, 0},  // below: commit turns on
      {4.2, 1},
  };
  CHECK(outputOf(cmp, inputs(100.0, 3.0, 0.0, 0.0)) == 1.0);  // t0: initial = on
  for (size_t k = 0; k < rows.size(); ++k) {
    INFO("step " << k << ", a = " << rows[k].a);
    CHECK(step(cmp, inputs(rows[k].a, 3.0)).outputs[0] == rows[k].expected);
  }
}

TEST_CASE("The comparators match an independent Schmitt trigger over swept inputs", "[switch]") {
  for (const std::string op : {"greater", "less"}) {
    INFO(op);
    PluginInstance cmp =
        make(switchPlugin(), {{"operation", op}, {"threshold", "0.2"}, {"hysteresis", "0.3"}});
    Schmitt ref{op == "greater", 0.2, 0.3};
    int changes = 0;
    double prev = ref.output();
    for (int n = 1; n <= 3000; ++n) {
      const double t = n * 1e-3;
      const double a = std::sin(7.0 * t) + 0.3 * std::sin(53.0 * t);
      const double b = 0.4 * std::cos(3.0 * t);
      const double got = step(cmp, inputs(a, b)).outputs[0];
      REQUIRE(got == ref.output());
      ref.commit(a, b);
      changes += got != prev;
      prev = got;
    }
    CHECK(changes >= 6);  // the sweep really exercised both edges several times
  }
}

TEST_CASE("Every switch operation gives the same outputs after many evaluates as after one",
          "[switch]") {
  for (const std::string op : {"greater", "less", "and", "or", "xor", "not", "select"}) {
    INFO(op);
    const std::vector<std::pair<std::string, std::string>> params = {
        {"operation", op}, {"threshold", "0.1"}, {"hysteresis", "0.25"}};
    PluginInstance a = make(switchPlugin(), params, "a"), b = make(switchPlugin(), params, "b");
    for (int n = 1; n <= 500; ++n) {
      const double t = n * 1e-3;
      const State s = inputs(std::sin(29.0 * t), std::cos(11.0 * t), 0.5 + std::sin(5.0 * t));
      for (double f : {-2.0, 3.0, 0.5})
        evaluate(a, inputs(f, -f, f, f * 1e-3));
      REQUIRE(step(a, s).outputs[0] == step(b, s).outputs[0]);
    }
  }
}

TEST_CASE("The switch refuses an unknown operation and a negative hysteresis, naming them",
          "[switch]") {
  CHECK_THAT(refusalOf(switchPlugin(), {{"operation", "grater"}}),
             Contains("operation") && Contains("did you mean 'greater'"));
  CHECK_THAT(refusalOf(switchPlugin(), {{"operation", "nand"}}),
             Contains("operation") && Contains("greater, less, and, or, not, xor, select"));
  CHECK_THAT(refusalOf(switchPlugin(), {}), Contains("operation"));
  CHECK_THAT(refusalOf(switchPlugin(), {{"operation", "greater"}, {"hysteresis", "-0.1"}}),
             Contains("hysteresis"));
}

TEST_CASE("The switch refuses a non-finite input instead of reading it as a 0 switch", "[switch]") {
  for (const std::string op : {"greater", "and", "not", "select"}) {
    INFO(op);
    PluginInstance sw = make(switchPlugin(), {{"operation", op}, {"initial", "true"}});
    double out[1] = {0.0};
    for (size_t port = 0; port < 3; ++port) {
      State s = inputs(1.0, 1.0, 1.0);
      s.inputs[port] = std::nan("");
      const std::string name = sw.plugin().descriptor->inputs[port].name;
      INFO("input " << name);
      PluginStatus st = sw.evaluate(s.context(), out, nullptr);
      CHECK(st.code == FTB_STATUS_ERROR);
      CHECK_THAT(std::string(st.message), Contains("'" + name + "'") && Contains("not finite"));
      st = sw.commit(s.context());
      CHECK(st.code == FTB_STATUS_ERROR);
    }
  }
  // A refused commit leaves the comparator's latch as it was (initial on).
  PluginInstance cmp = make(switchPlugin(), {{"operation", "greater"}, {"initial", "true"}});
  State s = inputs(std::nan(""), 0.0);
  CHECK(cmp.commit(s.context()).code == FTB_STATUS_ERROR);
  CHECK(outputOf(cmp, inputs(-1.0, 0.0)) == 1.0);
}
