// Helpers shared by the tests of the shipped plugins: loading a plugin from the build tree's
// plugin folder, instances from "name: value" text (lists as "[a, b]"), full step contexts, and
// a stepping loop that keeps the evaluate/commit protocol of the host.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "plugin_test_support.h"

namespace ftb::host::test {

/// The plugin `id` from the shipped library `file` (e.g. "pid.so"), loaded once per process.
inline const Plugin& shipped(const std::string& file, const std::string& id) {
  static std::map<std::string, Plugin> cache;
  auto it = cache.find(id);
  if (it == cache.end())
    it = cache.emplace(id, loadPlugin(std::string(FTB_SHIPPED_PLUGIN_DIR) + "/" + file, id)).first;
  return it->second;
}

/// An instance of `plugin` with `name: text` parameters (plugin_test_support.h: instantiate).
inline PluginInstance make(const Plugin& plugin,
                           const std::vector<std::pair<std::string, std::string>>& name_text,
                           const std::string& name = "dut") {
  return instantiate(plugin, name, name_text);
}

/// The error text of making an instance (schema refusal or the plugin's own refusal in create).
inline std::string refusalOf(const Plugin& plugin,
                             const std::vector<std::pair<std::string, std::string>>& name_text) {
  return inputErrorOf([&] { make(plugin, name_text); });
}

/// The engine state handed to a plugin, with its inputs (kept alive by this struct).
struct State {
  double time_s = 0.0;
  double step_size_s = 0.0;
  double crank_angle_rad = 0.0;
  double cycle_angle_rad = 0.0;
  double crank_speed_rad_s = 0.0;
  double crank_acceleration_rad_s2 = 0.0;
  std::vector<double> inputs;

  ftb_context_t context() const {
    ftb_context_t c{};
    c.struct_size = sizeof(ftb_context_t);
    c.time_s = time_s;
    c.step_size_s = step_size_s;
    c.crank_angle_rad = crank_angle_rad;
    c.cycle_angle_rad = cycle_angle_rad;
    c.crank_speed_rad_s = crank_speed_rad_s;
    c.crank_acceleration_rad_s2 = crank_acceleration_rad_s2;
    c.inputs = inputs.empty() ? nullptr : inputs.data();
    c.input_count = static_cast<uint32_t>(inputs.size());
    return c;
  }
};

/// Outputs and partials of one evaluate.
struct Evaluation {
  std::vector<double> outputs, d_dangle, d_dspeed;
};

/// evaluate() at `s`; fails the test when the plugin reports an error.
inline Evaluation evaluate(PluginInstance& inst, const State& s) {
  const size_t n = inst.outputCount();
  Evaluation e{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
               std::vector<double>(n, 0.0)};
  ftb_partials_t p{sizeof(ftb_partials_t), e.d_dangle.data(), e.d_dspeed.data()};
  const PluginStatus st = inst.evaluate(s.context(), e.outputs.data(), &p);
  INFO("evaluate failed: " << st.message);
  REQUIRE(st.ok());
  return e;
}

/// One converged host step at `s`: evaluate (as the last Newton iterate) then commit.
inline Evaluation step(PluginInstance& inst, const State& s) {
  Evaluation e = evaluate(inst, s);
  const PluginStatus st = inst.commit(s.context());
  INFO("commit failed: " << st.message);
  REQUIRE(st.ok());
  return e;
}

/// The index of output or input port `name` of an instance's plugin; fails when absent.
inline size_t outputIndex(const PluginInstance& inst, const std::string& name) {
  const ftb_plugin_t& d = *inst.plugin().descriptor;
  for (uint32_t k = 0; k < d.output_count; ++k)
    if (name == d.outputs[k].name) return k;
  FAIL("no output " << name);
  return 0;
}
inline size_t inputIndex(const PluginInstance& inst, const std::string& name) {
  const ftb_plugin_t& d = *inst.plugin().descriptor;
  for (uint32_t k = 0; k < d.input_count; ++k)
    if (name == d.inputs[k].name) return k;
  FAIL("no input " << name);
  return 0;
}

}  // namespace ftb::host::test
