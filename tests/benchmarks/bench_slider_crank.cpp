// Benchmark: steps per second of the rigid slider-crank at h = 5e-5 s (foundation issue, item 9).
//
//   bench_slider_crank [FTB_EXECUTABLE]
//
// 1. Kernel only: the mechanism of tests/core/kernel/slider_crank_model.h, 1 s of engine time
//    (20,000 steps) with each linear solver, best of 3, and the largest error against the closed
//    form (piston acceleration, big-end force) over the run.
// 2. Whole process: `ftb run examples/slider_crank/rigid.yaml --end-time 1` (YAML, sensors.csv
//    with 6 columns every step, summary.json), wall time of the process.
// Results go to stdout; tests/benchmarks/README.md keeps the numbers measured on the CI machine.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "slider_crank_model.h"
#include "solver/dynamic_solver.h"

using namespace ftb;

namespace {

constexpr double kStep = 5e-5;
constexpr int kSteps = 20000;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void kernelOnly(mbs::LinearSolver::Kind kind, const char* label) {
  test::SliderCrankData data;
  double best = 1e300;
  double err_a = 0.0, err_f = 0.0, max_a = 0.0, max_f = 0.0;
  double iterations = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    test::SliderCrank sc = test::buildSliderCrank(data);
    mbs::SolverSettings settings;
    settings.newton.matrix_updates = 1;
    settings.linear_solver = kind;
    mbs::DynamicSolver solver(*sc.mech, settings);
    if (!solver.initialize(0.0)) std::abort();
    const double t0 = now();
    for (int k = 0; k < kSteps; ++k)
      if (!solver.advance(kStep)) std::abort();
    best = std::min(best, now() - t0);
    iterations = double(solver.statistics().iterations) / kSteps;
    if (rep == 0) {
      // Accuracy over a second run of 0.05 s, sampled every step.
      test::SliderCrank sc2 = test::buildSliderCrank(data);
      mbs::DynamicSolver s2(*sc2.mech, settings);
      if (!s2.initialize(0.0)) std::abort();
      for (int k = 0; k < 1000; ++k) {
        if (!s2.advance(kStep)) std::abort();
        const auto ex = test::sliderCrankExact(data, sc2.main_bearing->coordinate());
        err_a = std::max(err_a, std::abs(sc2.piston->acceleration()[0] - ex.piston_a));
        err_f = std::max(err_f, std::abs(sc2.big_end->reactionForce_W().norm() - ex.big_end_force));
        max_a = std::max(max_a, std::abs(ex.piston_a));
        max_f = std::max(max_f, ex.big_end_force);
      }
    }
  }
  std::printf(
      "kernel only, %-44s %9.0f steps/s  (%.2f Newton it/step; error vs closed form: "
      "piston acc %.1e, big-end force %.1e)\n",
      label, kSteps / best, iterations, err_a / max_a, err_f / max_f);
}

}  // namespace

int main(int argc, char** argv) {
  kernelOnly(mbs::LinearSolver::Kind::kBlockSchur, "block Schur (auto choice):");
  kernelOnly(mbs::LinearSolver::Kind::kKlu, "SuiteSparse KLU:");
  kernelOnly(mbs::LinearSolver::Kind::kDense, "Eigen dense LU:");
  if (argc > 1) {
    const std::string ftb = argv[1];
    const std::string scenario = std::string(FTB_SOURCE_DIR) + "/examples/slider_crank/rigid.yaml";
    const std::string cmd =
        ftb + " run " + scenario + " --end-time 1 --quiet -o /tmp/ftb_bench_rigid";
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      const double t0 = now();
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "failed: %s\n", cmd.c_str());
        return 1;
      }
      best = std::min(best, now() - t0);
    }
    std::printf(
        "whole process (ftb run rigid.yaml, 1 s, sensors.csv every step): %9.0f steps/s "
        "(%.3f s wall)\n",
        kSteps / best, best);
  }
  return 0;
}
