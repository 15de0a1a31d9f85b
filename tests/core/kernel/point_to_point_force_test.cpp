// PointToPointForce as a zero-length spring (rest length 0, the points coincident at t = 0): its
// force k L n = k d needs no direction, so the element is a linear isotropic spring even through
// L = 0. A body held by it is a linear oscillator with ω² = k/m, and the trapezoidal rule's exact
// discrete solution of ẍ = −ω² x from x0 (ẋ0 = 0), or from x0 = 0 with ẋ0 = v0, is
//   x_n = x0 cos(nφ),   x_n = (v0/ω) sin(nφ),   φ = 2 atan(ωh/2)
// (the amplification matrix of the trapezoidal rule is a rotation by φ; x_1 = x0 cos φ and
// x_1 = h v0/(1 + (ωh)²/4) = (v0/ω) sin φ fix the phase).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "mechanism/mechanism.h"
#include "mechanism/point_to_point_force.h"
#include "solver/dynamic_solver.h"
#include "speed_controller.h"

using namespace ftb;

namespace {

constexpr double kMass = 1.0;         // [kg]
constexpr double kStiffness = 400.0;  // [N/m]: ω = 20 rad/s
constexpr double kStep = 1e-3;        // [s]: ωh = 0.02
constexpr int kSteps = 1000;          // 3.2 periods
// The problem is linear and the Newton matrix exact (k I), so each step is solved to round-off:
// ~1e-16 relative per step, accumulated over 1000 steps; 1e-11 of the amplitude leaves a factor
// 100 over that and is far below the scheme's own phase error against the continuous solution
// (n (ωh)³/12 ≈ 7e-4 rad after 1000 steps).
constexpr double kDiscreteTolerance = 1e-11;

double omega() {
  return std::sqrt(kStiffness / kMass);
}
double phasePerStep() {
  return 2.0 * std::atan(0.5 * omega() * kStep);
}

}  // namespace

TEST_CASE(
    "A body on a rail hanging from a zero-length spring whose points start coincident "
    "oscillates about m g/k with the trapezoidal rule's exact discrete solution",
    "[point_to_point_force]") {
  const double g = 9.81;
  const Vec3 p0(0.1, 0.0, 0.0);
  mbs::Mechanism mech;
  mech.setGravity(Vec3(0.0, -g, 0.0));
  mbs::RigidBody& bob = mech.addRigidBody("bob", kMass, p0, Vec3(1e-3, 1e-3, 1e-3).asDiagonal());
  mech.addJoint("rail", mbs::JointType::kPrismatic, bob, mech.ground(), p0, Vec3::UnitY());
  mech.addForce(std::make_unique<mbs::PointToPointForce>("tether", bob, p0, mech.ground(), p0,
                                                         kStiffness, 0.0, 0.0, nullptr));
  mbs::SolverSettings settings;
  settings.integrator = mbs::IntegratorParams::newmark();
  mbs::DynamicSolver solver(mech, settings);
  REQUIRE(solver.initialize(0.0));
  // y = y_eq + (0 − y_eq) cos(nφ) about the equilibrium y_eq = −m g/k.
  const double y_eq = -kMass * g / kStiffness;
  double worst = 0.0;
  for (int n = 1; n <= kSteps; ++n) {
    REQUIRE(solver.advance(kStep));
    const double y_exact = y_eq - y_eq * std::cos(n * phasePerStep());
    worst = std::max(worst, std::abs(bob.position().y() - y_exact));
  }
  INFO("largest deviation from the discrete solution " << worst << " m (amplitude "
                                                       << std::abs(y_eq) << " m)");
  CHECK(worst <= kDiscreteTolerance * std::abs(y_eq));
}

TEST_CASE(
    "A free body launched from the anchor of a zero-length spring swings through the anchor "
    "along its launch direction with the discrete solution (v0/ω) sin(nφ)",
    "[point_to_point_force]") {
  const Vec3 p0(0.2, -0.1, 0.3);
  const Vec3 v0 = Vec3(1.0, 2.0, -2.0) / 3.0;  // [m/s]
  mbs::Mechanism mech;
  // The spring acts at the centre of mass: no moment, the body does not rotate.
  mbs::RigidBody& body = mech.addRigidBody("body", kMass, p0, Vec3(2e-3, 3e-3, 4e-3).asDiagonal());
  mech.addForce(std::make_unique<mbs::PointToPointForce>("tether", body, p0, mech.ground(), p0,
                                                         kStiffness, 0.0, 0.0, nullptr));
  Eigen::Matrix<double, 6, 1> u0;
  u0 << v0, Vec3::Zero();
  body.setVelocity(u0);
  mbs::SolverSettings settings;
  settings.integrator = mbs::IntegratorParams::newmark();
  mbs::DynamicSolver solver(mech, settings);
  REQUIRE(solver.initialize(0.0));
  const double amplitude = v0.norm() / omega();
  double worst = 0.0;
  int sign_changes = 0;
  double s_prev = 0.0;
  for (int n = 1; n <= kSteps; ++n) {
    REQUIRE(solver.advance(kStep));
    const Vec3 x_exact = p0 + v0 / omega() * std::sin(n * phasePerStep());
    worst = std::max(worst, (body.position() - x_exact).norm());
    const double s = (body.position() - p0).dot(v0);
    if (n > 1 && (s > 0.0) != (s_prev > 0.0)) ++sign_changes;
    s_prev = s;
  }
  INFO("largest deviation from the discrete solution " << worst << " m (amplitude " << amplitude
                                                       << " m), " << sign_changes
                                                       << " passes through the anchor");
  CHECK(sign_changes >= 6);  // 3.2 periods: through L = 0 twice a period
  CHECK(worst <= kDiscreteTolerance * amplitude);
}

namespace {

// A slider on a rail along x pushed from a ground point behind it by an actuator whose
// magnitude −k (ṡ − ṡ_set) depends on the RAIL's rate (a force driven by another joint's
// state, like a gas force by the crank angle). m v̇ = −k (v − v_set): the trapezoidal rule's
// discrete solution is e_{n+1} = e_n (1 − a/2)/(1 + a/2), a = k h / m.
struct SliderRun {
  double worst_discrete = 0.0;
  mbs::SolverStatistics stats;
};

SliderRun pushSlider(double a, int steps, bool declare_partial) {
  const double v0 = 2.0, v_set = 0.5, gain = a * kMass / kStep;
  mbs::Mechanism mech;
  const Vec3 p0 = Vec3::Zero();
  mbs::RigidBody& slider =
      mech.addRigidBody("slider", kMass, p0, Vec3(1e-3, 1e-3, 1e-3).asDiagonal());
  mbs::Joint& rail =
      mech.addJoint("rail", mbs::JointType::kPrismatic, slider, mech.ground(), p0, Vec3::UnitX());
  test::SpeedController controller(rail, gain, v_set, declare_partial);
  mech.addForce(std::make_unique<mbs::PointToPointForce>(
      "pusher", slider, p0, mech.ground(), Vec3(-1.0, 0.0, 0.0), 0.0, 0.0, -1.0, &controller));
  mbs::SolverSettings settings;
  settings.integrator = mbs::IntegratorParams::newmark();
  mbs::DynamicSolver solver(mech, settings);
  solver.requestInitialRate(rail, v0);
  REQUIRE(solver.initialize(0.0));
  SliderRun r;
  double e = v0 - v_set;
  const double factor = (1.0 - 0.5 * a) / (1.0 + 0.5 * a);
  for (int n = 1; n <= steps; ++n) {
    REQUIRE(solver.advance(kStep));
    e *= factor;
    r.worst_discrete = std::max(r.worst_discrete, std::abs(rail.rate() - v_set - e) / (v0 - v_set));
  }
  r.stats = solver.statistics();
  return r;
}

}  // namespace

TEST_CASE(
    "An actuator between two points driven by a joint's rate follows the trapezoidal rule's "
    "discrete solution, and declaring its partial saves Newton iterations",
    "[point_to_point_force]") {
  // Linear problem: with the partial the Newton matrix is exact and every step converges in one
  // correction; hidden, the iteration still converges to the same solution, but only to the
  // Newton tolerances (1e-8 of the step's increment, accumulated over the run): 1e-6.
  constexpr double kSameSolution = 1e-6;
  for (double a : {0.05, 0.5}) {
    const int steps = 100;
    const SliderRun with = pushSlider(a, steps, true);
    const SliderRun without = pushSlider(a, steps, false);
    INFO("k h / m = " << a << ": iterations with the partial " << with.stats.iterations
                      << ", hidden " << without.stats.iterations << "; deviations "
                      << with.worst_discrete << " and " << without.worst_discrete);
    CHECK(with.worst_discrete <= kDiscreteTolerance);
    CHECK(without.worst_discrete <= kSameSolution);
    CHECK(with.stats.iterations < without.stats.iterations);
    CHECK(with.stats.iterations <= steps + 1);
  }
}
