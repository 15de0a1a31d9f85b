// The single-DOF oscillator — a rigid body on a prismatic joint to ground, held by a linear
// spring (PointToPointForce) to ground, no damping — against the closed-form properties of the
// integrators: the trapezoidal rule's exact discrete period and energy conservation, and the
// spectral radii of HHT-α and generalised-α computed here from their original amplification
// matrices (Hilber, Hughes & Taylor, Earthq. Eng. Struct. Dyn. 5, 1977; Chung & Hulbert,
// J. Appl. Mech. 60, 1993), independently of the kernel's Arnold–Brüls form.
//
// The measured amplification: the kernel's (x_n, v_n) sequence of a linear 3-stage scheme obeys
// the characteristic recurrence y_{n+1} = c1 y_n + c2 y_{n−1} + c3 y_{n−2} of its amplification
// matrix (Cayley–Hamilton), for any start. A least-squares fit of c over the whole record and
// the roots of λ³ − c1 λ² − c2 λ − c3 give the eigenvalues the run actually realised; the
// principal pair λ = ρ e^{±iφ} fixes the decay ρ per step, the phase φ per step, the period
// 2πh/φ and the decay per cycle ρ^{2π/φ}.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <vector>

#include "mechanism/mechanism.h"
#include "mechanism/point_to_point_force.h"
#include "solver/dynamic_solver.h"

using namespace ftb;
using Complex = std::complex<double>;

namespace {

constexpr double kMass = 2.0;                           // [kg]
constexpr double kOmega = 2.0 * M_PI;                   // natural frequency [rad/s]
constexpr double kStiffness = kMass * kOmega * kOmega;  // [N/m]
constexpr double kX0 = 0.01;                            // initial displacement from equilibrium [m]

// The problem is linear and Newton's matrix exact, so each step is solved to round-off. What
// remains is the round-off of the spring force k(L − L0): ~ε·L/x0 relative per step, L being the
// anchor distance (see anchorDistance). Accumulated over at most 1000 steps it grows at most
// linearly: the tolerances below are 1000 times the per-step round-off — 2e-11 (ωh ≤ 2) to
// 2e-8 (ωh = 100) — and still far below any integrator effect (the smallest one checked, HHT's
// decay of 5e-4 per step at ωh = 1, is 1e6 times larger).
constexpr double kRoundoffGrowth = 1e3;
// As ωh → ∞ the principal and spurious roots of gen.-α (and of HHT at α = ⅓) meet in a double
// root at −ρ∞, so the radius approaches ρ∞ like (ωh)^(-1/2): ~1e-5 relative at ωh = 1e8.
constexpr double kRhoInfinityTolerance = 1e-4;
constexpr double kLargeOmegaH = 1e8;

struct Oscillator {
  std::unique_ptr<mbs::Mechanism> mech;
  mbs::Body* mass = nullptr;
};

/// Spring anchor on the +x axis, at the spring's rest length from the equilibrium x = 0 [m].
/// The spring is linear only while the body stays on its side of the anchor, in every Newton
/// iterate: the constant-acceleration predictor moves the body by up to ~2(ωh)² x0, so the
/// anchor sits 10(ωh)² x0 + 1 m away. (A larger distance costs precision: the spring force
/// k(L − L0) carries the round-off of L, ~1e-16·L.)
double anchorDistance(double omega_h) {
  return 10.0 * omega_h * omega_h * kX0 + 1.0;
}

/// Tolerance of the closed-form comparisons at ωh, relative to x0 (see kRoundoffGrowth).
double roundoffTolerance(double omega_h) {
  return kRoundoffGrowth * std::numeric_limits<double>::epsilon() * anchorDistance(omega_h) / kX0;
}

/// The body starts at x = x0, the spring's rest length puts the equilibrium at x = 0, v0 = 0.
Oscillator buildOscillator(double omega_h) {
  Oscillator o;
  o.mech = std::make_unique<mbs::Mechanism>();
  const Vec3 p0(kX0, 0.0, 0.0);
  o.mass = &o.mech->addRigidBody("mass", kMass, p0, Vec3(0.1, 0.2, 0.3).asDiagonal());
  o.mech->addJoint("slide", mbs::JointType::kPrismatic, *o.mass, o.mech->ground(), p0,
                   Vec3::UnitX());
  o.mech->addForce(std::make_unique<mbs::PointToPointForce>(
      "spring", *o.mass, p0, o.mech->ground(), Vec3(anchorDistance(omega_h), 0, 0), kStiffness, 0.0,
      anchorDistance(omega_h), nullptr));
  return o;
}

struct Record {
  std::vector<double> x, v;  // displacement [m] and velocity [m/s] at t_n, n = 0..N
};

Record runOscillator(const mbs::IntegratorParams& scheme, double omega_h, int steps,
                     bool projection) {
  Oscillator o = buildOscillator(omega_h);
  mbs::SolverSettings settings;
  settings.integrator = scheme;
  settings.projection = projection;
  mbs::DynamicSolver solver(*o.mech, settings);
  REQUIRE(solver.initialize(0.0));
  const double h = omega_h / kOmega;
  Record r;
  auto sample = [&] {
    r.x.push_back(o.mass->position().x());
    r.v.push_back(o.mass->velocity()[0]);
  };
  sample();
  for (int n = 0; n < steps; ++n) {
    REQUIRE(solver.advance(h));
    sample();
    // Still on the spring's linear branch (no scheme here amplifies the initial amplitude).
    REQUIRE(std::abs(r.x.back()) < 1.5 * kX0);
  }
  // Each step solved at its full size: the record is the scheme's, not a cut sub-step's.
  REQUIRE(solver.statistics().step_cuts == 0);
  return r;
}

/// The principal eigenvalue (upper half plane) realised by a run: least-squares fit of the
/// 3-term characteristic recurrence to x/x0 and v/(ω x0), roots of its polynomial.
Complex measuredPrincipalRoot(const Record& r) {
  const int N = static_cast<int>(r.x.size());
  Eigen::MatrixXd A(2 * (N - 3), 3);
  Eigen::VectorXd b(2 * (N - 3));
  int row = 0;
  for (const auto* seq : {&r.x, &r.v}) {
    const double scale = seq == &r.x ? 1.0 / kX0 : 1.0 / (kOmega * kX0);
    for (int n = 2; n + 1 < N; ++n, ++row) {
      A.row(row) << (*seq)[n] * scale, (*seq)[n - 1] * scale, (*seq)[n - 2] * scale;
      b[row] = (*seq)[n + 1] * scale;
    }
  }
  // Minimum-norm solution: when a mode is absent from the data (the trapezoidal rule has only
  // two) the recurrence is not unique, but every solution contains the realised roots.
  const Eigen::Vector3d c = A.completeOrthogonalDecomposition().solve(b);
  Eigen::Matrix3d companion;
  companion << c[0], c[1], c[2], 1, 0, 0, 0, 1, 0;
  const Eigen::Vector3cd roots = Eigen::EigenSolver<Eigen::Matrix3d>(companion).eigenvalues();
  Complex best = roots[0];
  for (int k = 1; k < 3; ++k)
    if (roots[k].imag() > best.imag()) best = roots[k];
  return best;
}

/// HHT (1977) for M ẍ + K x = 0 with α_H = −α ∈ [−⅓, 0], state X = (d, h v, h² a):
///   a_{n+1} + (1 + α_H) Ω² d_{n+1} − α_H Ω² d_n = 0     (Ω = ωh, divided by M, times h²)
///   d_{n+1} = d_n + h v_n + h² [(½ − β) a_n + β a_{n+1}]
///   v_{n+1} = v_n + h [(1 − γ) a_n + γ a_{n+1}]
/// written L X_{n+1} = R X_n. With α = 0 and free β, γ it is Newmark's amplification matrix.
Eigen::Matrix3d hhtAmplification(double alpha, double beta, double gamma, double omega_h) {
  const double aH = -alpha, W2 = omega_h * omega_h;
  Eigen::Matrix3d L, R;
  L << (1.0 + aH) * W2, 0.0, 1.0,  //
      1.0, 0.0, -beta,             //
      0.0, 1.0, -gamma;
  R << aH * W2, 0.0, 0.0,    //
      1.0, 1.0, 0.5 - beta,  //
      0.0, 1.0, 1.0 - gamma;
  return L.partialPivLu().solve(R);
}
Eigen::Matrix3d hhtAmplification(double alpha, double omega_h) {
  // HHT's own parameter choice: γ = (1 − 2α_H)/2, β = (1 − α_H)²/4.
  return hhtAmplification(alpha, 0.25 * (1.0 + alpha) * (1.0 + alpha), 0.5 + alpha, omega_h);
}

/// Chung & Hulbert (1993): M[(1 − α_m) a_{n+1} + α_m a_n] + K[(1 − α_f) d_{n+1} + α_f d_n] = 0
/// with the Newmark relations above and their optimal parameters for a given ρ∞:
///   α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f, β = ¼(1 − α_m + α_f)².
Eigen::Matrix3d generalizedAlphaAmplification(double rho_inf, double omega_h) {
  const double am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0), af = rho_inf / (rho_inf + 1.0);
  const double gamma = 0.5 - am + af, beta = 0.25 * (1.0 - am + af) * (1.0 - am + af);
  const double W2 = omega_h * omega_h;
  Eigen::Matrix3d L, R;
  L << (1.0 - af) * W2, 0.0, 1.0 - am,  //
      1.0, 0.0, -beta,                  //
      0.0, 1.0, -gamma;
  R << -af * W2, 0.0, -am,   //
      1.0, 1.0, 0.5 - beta,  //
      0.0, 1.0, 1.0 - gamma;
  return L.partialPivLu().solve(R);
}

Complex principalEigenvalue(const Eigen::Matrix3d& A) {
  const Eigen::Vector3cd ev = Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues();
  Complex best = ev[0];
  for (int k = 1; k < 3; ++k)
    if (ev[k].imag() > best.imag()) best = ev[k];
  return best;
}

double spectralRadius(const Eigen::Matrix3d& A) {
  return Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues().cwiseAbs().maxCoeff();
}

/// Steps for the record: until the principal mode has decayed to 1e-5, at most 1000. Further
/// decay would only add rows dominated by the spring's round-off (see anchorDistance; the last
/// case checks that the solver keeps going at round-off amplitude).
int stepsFor(Complex lambda) {
  const double rho = std::abs(lambda);
  const double n = rho < 1.0 ? std::log(1e-5) / std::log(rho) : 1000.0;
  return static_cast<int>(std::min(n, 1000.0));
}

/// Compare the realised principal root of the kernel with the closed-form one.
void checkAmplification(const mbs::IntegratorParams& scheme, double omega_h, Complex expected,
                        bool projection) {
  const Record r = runOscillator(scheme, omega_h, stepsFor(expected), projection);
  const Complex got = measuredPrincipalRoot(r);
  const double rho_e = std::abs(expected), rho_g = std::abs(got);
  const double phi_e = std::arg(expected), phi_g = std::arg(got);
  const double cycle_e = std::pow(rho_e, 2.0 * M_PI / phi_e);
  const double cycle_g = std::pow(rho_g, 2.0 * M_PI / phi_g);
  INFO(scheme.describe() << ", ωh = " << omega_h << ", projection " << (projection ? "on" : "off")
                         << ": ρ expected " << rho_e << " got " << rho_g << " (rel. error "
                         << std::abs(rho_g / rho_e - 1.0) << "); phase/step expected " << phi_e
                         << " got " << phi_g << "; decay per cycle expected " << cycle_e << " got "
                         << cycle_g);
  const double tol = roundoffTolerance(omega_h);
  CHECK(std::abs(rho_g / rho_e - 1.0) <= tol);
  CHECK(std::abs(phi_g - phi_e) <= tol);
  // ln(decay per cycle) = (2π/φ) ln ρ: its error is (2π/φ)(δρ/ρ − ln ρ · δφ/φ).
  CHECK(std::abs(cycle_g / cycle_e - 1.0) <=
        tol * 2.0 * M_PI / phi_e * (1.0 - std::log(rho_e) / phi_e));
}

}  // namespace

TEST_CASE(
    "Trapezoidal Newmark keeps the oscillator's amplitude and has the exact discrete period "
    "2πh/(2 atan(ωh/2)) at ωh from 0.1 to 10",
    "[oscillator][validation]") {
  for (bool projection : {true, false})
    for (double omega_h : {0.1, 0.5, 1.0, 2.0, 10.0}) {
      const double phi = 2.0 * std::atan(omega_h / 2.0);  // phase per step
      const double h = omega_h / kOmega;
      const double period_exact = 2.0 * M_PI * h / phi;
      const int steps = 1000;
      const Record r = runOscillator(mbs::IntegratorParams::newmark(), omega_h, steps, projection);
      // The discrete solution in closed form: x_n = x0 cos(nφ) (the trapezoidal rule is the
      // Cayley transform of the oscillator, a rotation by φ in the (ωx, v) plane).
      double worst = 0.0;
      for (int n = 0; n <= steps; ++n)
        worst = std::max(worst, std::abs(r.x[static_cast<size_t>(n)] - kX0 * std::cos(n * phi)));
      const Complex got = measuredPrincipalRoot(r);
      const double period = 2.0 * M_PI * h / std::arg(got);
      INFO("ωh = " << omega_h << ", projection " << (projection ? "on" : "off") << ": period "
                   << period << " s vs " << period_exact << " s (rel. error "
                   << period / period_exact - 1.0 << "), amplitude ratio per step " << std::abs(got)
                   << ", max |x_n − x0 cos nφ|/x0 = " << worst / kX0);
      CHECK(std::abs(period / period_exact - 1.0) <= roundoffTolerance(omega_h));
      CHECK(std::abs(std::abs(got) - 1.0) <= roundoffTolerance(omega_h));
      CHECK(worst / kX0 <= roundoffTolerance(omega_h));
    }
}

TEST_CASE(
    "Trapezoidal Newmark conserves the oscillator's energy ½kx² + ½mv² to round-off at any "
    "step size",
    "[oscillator]") {
  for (double omega_h : {0.05, 1.0, 20.0}) {
    Oscillator o = buildOscillator(omega_h);
    mbs::SolverSettings settings;
    settings.integrator = mbs::IntegratorParams::newmark();
    mbs::DynamicSolver solver(*o.mech, settings);
    REQUIRE(solver.initialize(0.0));
    auto energy = [&] {
      const double x = o.mass->position().x(), v = o.mass->velocity()[0];
      return 0.5 * kStiffness * x * x + 0.5 * kMass * v * v;
    };
    const double e0 = energy();
    double worst = 0.0;
    for (int n = 0; n < 1000; ++n) {
      REQUIRE(solver.advance(omega_h / kOmega));
      worst = std::max(worst, std::abs(energy() / e0 - 1.0));
    }
    INFO("ωh = " << omega_h << ": largest relative energy change " << worst);
    CHECK(worst <= 2.0 * roundoffTolerance(omega_h));  // energy is quadratic in the amplitude
  }
}

TEST_CASE(
    "HHT-α damps the oscillator by exactly the spectral radius of the original HHT (1977) "
    "amplification matrix, at moderate and large ωh, with and without projection",
    "[oscillator][validation]") {
  for (double alpha : {0.1, 0.3})
    for (double omega_h : {1.0, 100.0})
      for (bool projection : {true, false})
        checkAmplification(mbs::IntegratorParams::hht(alpha), omega_h,
                           principalEigenvalue(hhtAmplification(alpha, omega_h)), projection);
}

TEST_CASE(
    "Generalised-α damps the oscillator by exactly the spectral radius of the Chung–Hulbert "
    "(1993) amplification matrix, at moderate and large ωh, with and without projection",
    "[oscillator][validation]") {
  for (double rho_inf : {0.8, 0.6})
    for (double omega_h : {1.0, 100.0})
      for (bool projection : {true, false})
        checkAmplification(mbs::IntegratorParams::generalizedAlpha(rho_inf), omega_h,
                           principalEigenvalue(generalizedAlphaAmplification(rho_inf, omega_h)),
                           projection);
}

TEST_CASE(
    "IntegratorParams::rhoInfinity equals the spectral radius of the Newmark, HHT and "
    "Chung–Hulbert amplification matrices as ωh → ∞",
    "[oscillator]") {
  for (double alpha : {0.05, 0.1, 0.3}) {
    const double rho = spectralRadius(hhtAmplification(alpha, kLargeOmegaH));
    CHECK(std::abs(rho / mbs::IntegratorParams::hht(alpha).rhoInfinity() - 1.0) <=
          kRhoInfinityTolerance);
    CHECK(std::abs(rho / ((1.0 - alpha) / (1.0 + alpha)) - 1.0) <= kRhoInfinityTolerance);
  }
  for (double rho_inf : {0.3, 0.6, 0.8, 1.0}) {
    const double rho = spectralRadius(generalizedAlphaAmplification(rho_inf, kLargeOmegaH));
    CHECK(std::abs(rho / mbs::IntegratorParams::generalizedAlpha(rho_inf).rhoInfinity() - 1.0) <=
          kRhoInfinityTolerance);
  }
  // Newmark with γ > ½ (dissipative) and the trapezoidal rule (ρ∞ = 1).
  for (const auto& bg : {std::pair<double, double>{0.3025, 0.6}, {0.25, 0.5}, {0.36, 0.7}}) {
    const double rho = spectralRadius(hhtAmplification(0.0, bg.first, bg.second, kLargeOmegaH));
    CHECK(std::abs(rho / mbs::IntegratorParams::newmark(bg.first, bg.second).rhoInfinity() - 1.0) <=
          kRhoInfinityTolerance);
  }
}

TEST_CASE(
    "The velocity/acceleration projection leaves the free coordinate of a prismatic "
    "oscillator unchanged to round-off, for every scheme",
    "[oscillator]") {
  // In the kernel's form u̇_{n+1} already satisfies M u̇ = f at the converged state and G u = 0
  // holds for a linear constraint, so the projected u, u̇ and the pseudo-acceleration
  // recomputed from its defining relation equal Newton's to round-off.
  struct Case {
    mbs::IntegratorParams scheme;
    Eigen::Matrix3d (*amplification)(double omega_h);
  };
  const Case cases[] = {
      {mbs::IntegratorParams::newmark(),
       [](double w) { return hhtAmplification(0.0, 0.25, 0.5, w); }},
      {mbs::IntegratorParams::newmark(0.3025, 0.6),
       [](double w) { return hhtAmplification(0.0, 0.3025, 0.6, w); }},
      {mbs::IntegratorParams::hht(0.3), [](double w) { return hhtAmplification(0.3, w); }},
      {mbs::IntegratorParams::generalizedAlpha(0.6),
       [](double w) { return generalizedAlphaAmplification(0.6, w); }},
  };
  for (const Case& c : cases)
    for (double omega_h : {0.3, 3.0, 100.0}) {
      const mbs::IntegratorParams& scheme = c.scheme;
      const int steps = std::min(200, stepsFor(principalEigenvalue(c.amplification(omega_h))));
      const Record on = runOscillator(scheme, omega_h, steps, true);
      const Record off = runOscillator(scheme, omega_h, steps, false);
      double dx = 0.0, dv = 0.0;
      for (size_t n = 0; n < on.x.size(); ++n) {
        dx = std::max(dx, std::abs(on.x[n] - off.x[n]) / kX0);
        dv = std::max(dv, std::abs(on.v[n] - off.v[n]) / (kOmega * kX0));
      }
      INFO(scheme.describe() << ", ωh = " << omega_h << ": max |Δx|/x0 = " << dx
                             << ", max |Δv|/(ω x0) = " << dv);
      CHECK(dx <= roundoffTolerance(omega_h));
      CHECK(dv <= roundoffTolerance(omega_h));
    }
}

TEST_CASE(
    "A dissipative scheme brings the undamped oscillator to rest and keeps advancing without "
    "step cuts once the motion has decayed to round-off",
    "[oscillator]") {
  // Toward an unloaded rest the residual reference shrinks to the round-off of the spring force
  // (ε·k·L) and the relative residual test cannot be met: the solver must recognise the
  // round-off floor (residual stagnation with the displacement test met) and keep advancing.
  const double omega_h = 3.0;
  Oscillator o = buildOscillator(omega_h);
  mbs::SolverSettings settings;
  settings.integrator = mbs::IntegratorParams::newmark(0.3025, 0.6);  // ρ∞ = 0.82
  mbs::DynamicSolver solver(*o.mech, settings);
  REQUIRE(solver.initialize(0.0));
  int n = 0;
  bool ok = true;
  for (; n < 400 && ok; ++n)
    ok = solver.advance(omega_h / kOmega);
  INFO("stopped after " << n << " steps at x = " << o.mass->position().x() << " m, "
                        << solver.statistics().step_cuts << " step cuts; "
                        << solver.failure().message);
  CHECK(ok);
  CHECK(solver.statistics().step_cuts == 0);
  // At rest: at ωh = 3 this scheme's amplitude shrinks by ρ = 0.871 per step (root of its
  // characteristic polynomial), 1e-24 after 400 steps: only the spring force's round-off is left
  // (see kRoundoffGrowth).
  CHECK(std::abs(o.mass->position().x()) <= roundoffTolerance(omega_h) * kX0);
  CHECK(std::abs(o.mass->velocity()[0]) <= roundoffTolerance(omega_h) * kOmega * kX0);
}
