// Stepping a single-input signal block (ftb.filter, ftb.transfer_function) through the host's
// protocol: evaluate at t0 with h = 0 (never committed), then evaluate + commit per step.
#pragma once

#include <functional>
#include <vector>

#include "shipped_plugin_support.h"

namespace ftb::host::test {

/// The samples (t_n, y_n), n = 1 .. steps, of output 0.
struct SignalRun {
  std::vector<double> t, y;
};

/// Runs `block` on input u(t) (its only input) over `steps` steps; step n (n >= 1) has size
/// h_of(n), so a run may change its step like a phase of the host does.
inline SignalRun runSignal(PluginInstance& block, const std::function<double(double)>& u,
                           long steps, const std::function<double(long)>& h_of) {
  SignalRun r;
  State s;
  s.inputs = {u(0.0)};
  evaluate(block, s);
  for (long n = 1; n <= steps; ++n) {
    s.step_size_s = h_of(n);
    s.time_s += s.step_size_s;
    s.inputs = {u(s.time_s)};
    r.t.push_back(s.time_s);
    r.y.push_back(step(block, s).outputs[0]);
  }
  return r;
}

/// The same with a constant step h.
inline SignalRun runSignal(PluginInstance& block, const std::function<double(double)>& u,
                           long steps, double h) {
  return runSignal(block, u, steps, [h](long) { return h; });
}

}  // namespace ftb::host::test
