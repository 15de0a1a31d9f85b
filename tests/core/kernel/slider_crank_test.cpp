// The rigid slider-crank at 14,500 r/min against its closed form.
#include <catch2/catch.hpp>
#include <cmath>

#include "slider_crank_model.h"
#include "solver/dynamic_solver.h"

using namespace ftb;

namespace {
// The foundation issue's accuracy bar for piston position, acceleration and big-end force,
// relative to each quantity's peak magnitude over the run.
constexpr double kClosedFormTolerance = 2e-3;

struct Errors {
  double x = 0, a = 0, f = 0;
  double x_max = 0, a_max = 0, f_max = 0;
};

Errors runSliderCrank(mbs::SolverSettings settings, double h, double end_time) {
  test::SliderCrankData data;
  test::SliderCrank sc = test::buildSliderCrank(data);
  mbs::DynamicSolver solver(*sc.mech, settings);
  REQUIRE(solver.initialize(0.0));
  Errors e;
  auto sample = [&] {
    const double theta = sc.main_bearing->coordinate();
    const auto exact = test::sliderCrankExact(data, theta);
    const Vec3 p = sc.small_end->point_W();
    const double a_pin = sc.piston->acceleration()[0];  // rigid piston: pin acceleration = COM's
    const double f = sc.big_end->reactionForce_W().norm();
    e.x = std::max(e.x, std::abs(p.x() - exact.piston_x));
    e.a = std::max(e.a, std::abs(a_pin - exact.piston_a));
    e.f = std::max(e.f, std::abs(f - exact.big_end_force));
    e.x_max = std::max(e.x_max, std::abs(exact.piston_x));
    e.a_max = std::max(e.a_max, std::abs(exact.piston_a));
    e.f_max = std::max(e.f_max, std::abs(exact.big_end_force));
  };
  sample();
  const int steps = static_cast<int>(std::lround(end_time / h));
  for (int k = 0; k < steps; ++k) {
    REQUIRE(solver.advance(h));
    sample();
  }
  return e;
}
}  // namespace

TEST_CASE(
    "Rigid slider-crank at 14,500 r/min matches the closed-form piston position, "
    "acceleration and big-end force to 0.2 %",
    "[slider_crank]") {
  mbs::SolverSettings settings;
  settings.integrator = mbs::IntegratorParams::newmark();
  settings.newton.matrix_updates = 1;
  const Errors e = runSliderCrank(settings, 5e-5, 0.05);
  INFO("piston position error " << e.x / e.x_max << ", acceleration " << e.a / e.a_max
                                << ", big-end force " << e.f / e.f_max);
  CHECK(e.x / e.x_max < kClosedFormTolerance);
  CHECK(e.a / e.a_max < kClosedFormTolerance);
  CHECK(e.f / e.f_max < kClosedFormTolerance);
}

TEST_CASE(
    "Every integrator and linear solver gives the closed-form slider-crank to 0.2 %, with "
    "the Newton matrix refreshed each step or reused across steps",
    "[slider_crank]") {
  const std::pair<const char*, mbs::IntegratorParams> schemes[] = {
      {"newmark", mbs::IntegratorParams::newmark()},
      {"hht 0.1", mbs::IntegratorParams::hht(0.1)},
      {"generalised-alpha 0.8", mbs::IntegratorParams::generalizedAlpha(0.8)}};
  const mbs::LinearSolver::Kind kinds[] = {mbs::LinearSolver::Kind::kBlockSchur,
                                           mbs::LinearSolver::Kind::kKlu,
                                           mbs::LinearSolver::Kind::kDense};
  for (const auto& [name, params] : schemes) {
    for (const auto kind : kinds) {
      for (const int updates : {1, 0}) {
        mbs::SolverSettings settings;
        settings.integrator = params;
        settings.linear_solver = kind;
        settings.newton.matrix_updates = updates;
        const Errors e = runSliderCrank(settings, 5e-5, 0.01);
        INFO(name << ", solver " << static_cast<int>(kind) << ", matrix_updates " << updates
                  << ": acceleration error " << e.a / e.a_max << ", force error " << e.f / e.f_max);
        CHECK(e.x / e.x_max < kClosedFormTolerance);
        CHECK(e.a / e.a_max < kClosedFormTolerance);
        CHECK(e.f / e.f_max < kClosedFormTolerance);
      }
    }
  }
}

TEST_CASE("With matrix_updates 0 the Newton factorisation is kept across steps", "[slider_crank]") {
  test::SliderCrankData data;
  test::SliderCrank sc = test::buildSliderCrank(data);
  mbs::SolverSettings settings;
  settings.newton.matrix_updates = 0;
  settings.projection = false;  // count only Newton's own factorisations
  mbs::DynamicSolver solver(*sc.mech, settings);
  REQUIRE(solver.initialize(0.0));
  constexpr int kSteps = 400;
  for (int k = 0; k < kSteps; ++k)
    REQUIRE(solver.advance(5e-5));
  INFO("factorisations " << solver.statistics().factorizations << ", iterations "
                         << solver.statistics().iterations);
  // Refreshed only when the contraction rate drops: far fewer than one per step.
  CHECK(solver.statistics().factorizations < kSteps / 2);
  CHECK(solver.statistics().step_cuts == 0);
}
