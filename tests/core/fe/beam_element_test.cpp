#include "fe/beam_element.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "fe/fe_assembly.h"
#include "timoshenko_closed_form.h"

using namespace ftb::fe;
using ftb::fe::test::BeamEnd;
using ftb::fe::test::BeamSection;
using ftb::fe::test::timoshenkoFrequencies;

namespace {

// Steel, a solid circular section of radius r.
struct Bar {
  double E = 210e9, nu = 0.3, rho = 7850.0;
  double r = 0.01;
  double L = 1.0;
  double K = 0.0;  // shear factor (Nastran K1 = K2); 0: no shear flexibility
  double G() const { return E / (2 * (1 + nu)); }
  double A() const { return M_PI * r * r; }
  double I() const { return M_PI * std::pow(r, 4) / 4; }
  BeamSection section() const {
    BeamSection s;
    s.E = E;
    s.rho = rho;
    s.A = A();
    s.I = I();
    s.kappa_G_A = K > 0 ? K * G() * A() : 0.0;
    return s;
  }
};

// n CBAR elements from the origin along `dir`; v defines the element x-y plane. When
// `element_frames` is set, every node's displacement system CD is the element frame, so SPC
// components 1..6 are the element's axial, y, z and rotations about x, y, z.
FeModel beamLine(const Bar& bar, int n, const Eigen::Vector3d& dir, const Eigen::Vector3d& v,
                 bool element_frames, double I1_over_I2 = 1.0) {
  FeModel m;
  const Eigen::Vector3d ex = dir.normalized();
  const Eigen::Vector3d ez = ex.cross(v).normalized();
  const Eigen::Vector3d ey = ez.cross(ex);
  Eigen::Matrix3d axes;
  axes << ex, ey, ez;
  for (int i = 0; i <= n; ++i) {
    Node node;
    node.id = i + 1;
    node.x_basic = (bar.L * i / n) * ex;
    if (element_frames) {
      node.cd = 1;
      node.cd_axes = axes;
    }
    m.nodes[node.id] = node;
  }
  for (int i = 0; i < n; ++i) {
    Element e;
    e.id = 100 + i;
    e.type = ElementType::kBeam;
    e.pid = 1;
    e.nodes = {i + 1, i + 2};
    e.orientation_basic = v;
    e.card = "CBAR";
    m.elements[e.id] = e;
  }
  Property p;
  p.id = 1;
  p.kind = Property::Kind::kBeam;
  p.mid = 1;
  p.A = bar.A();
  p.I1 = bar.I() * I1_over_I2;
  p.I2 = bar.I();
  p.J = 2 * bar.I();
  p.K1 = p.K2 = bar.K;
  p.card = "PBAR";
  m.properties[1] = p;
  Material mat;
  mat.id = 1;
  mat.E = bar.E;
  mat.nu = bar.nu;
  mat.G = bar.G();
  mat.rho = bar.rho;
  m.materials[1] = mat;
  return m;
}

void fix(FeModel& m, Id node, int components) {
  m.spcs.push_back({1, node, components, 0.0, {}});
}

// Plane-1 bending only (element x-y plane): keep v (2) and θz (6) free at every node.
void restrictToPlane1(FeModel& m) {
  for (const auto& [id, n] : m.nodes)
    fix(m, id, 1345);
}

Eigen::VectorXd frequenciesRadS(const FeAssembly& a) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(a.freeStiffness());
  const Eigen::MatrixXd M = Eigen::MatrixXd(a.freeMass());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

// Observed order of convergence between successive halvings of h.
double observedOrder(double e_coarse, double e_fine) {
  return std::log2(e_coarse / e_fine);
}

}  // namespace

TEST_CASE(
    "The Timoshenko reference reproduces the textbook Euler-Bernoulli roots and the "
    "simply-supported Timoshenko formula") {
  constexpr double kRootTol = 1e-9;  // the textbook roots are given to 9-10 digits
  Bar bar;
  BeamSection s = bar.section();
  s.rotary_inertia = false;
  const double scale = std::sqrt(s.E * s.I / (s.rho * s.A)) / (bar.L * bar.L);
  const double cantilever[] = {1.875104069, 4.694091133, 7.854757438, 10.99554073};
  const double free_free[] = {4.730040745, 7.853204624, 10.99560784, 14.13716549};
  const auto wc = timoshenkoFrequencies(s, bar.L, BeamEnd::kClamped, BeamEnd::kFree, 4);
  const auto wf = timoshenkoFrequencies(s, bar.L, BeamEnd::kFree, BeamEnd::kFree, 4);
  const auto ws = timoshenkoFrequencies(s, bar.L, BeamEnd::kPinned, BeamEnd::kPinned, 3);
  REQUIRE(wc.size() == 4);
  REQUIRE(wf.size() == 4);
  REQUIRE(ws.size() == 3);
  for (int k = 0; k < 4; ++k) {
    CHECK(wc[k] == Approx(std::pow(cantilever[k], 2) * scale).epsilon(kRootTol));
    CHECK(wf[k] == Approx(std::pow(free_free[k], 2) * scale).epsilon(kRootTol));
  }
  // Simply supported thick beam: the 2×2 determinant for w = W sin kx, ψ = Ψ cos kx.
  Bar thick;
  thick.r = 0.1;
  thick.K = 0.9;
  const BeamSection t = thick.section();
  const auto wt = timoshenkoFrequencies(t, thick.L, BeamEnd::kPinned, BeamEnd::kPinned, 3);
  REQUIRE(wt.size() == 3);
  for (int n = 1; n <= 3; ++n) {
    const double k = n * M_PI / thick.L, kGA = t.kappa_G_A, rA = t.rho * t.A, rI = t.rho * t.I;
    const double a = rA * rI, b = kGA * k * k * rI + rA * t.E * t.I * k * k + rA * kGA,
                 c = kGA * t.E * t.I * std::pow(k, 4);
    const double w2 = (b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
    CHECK(wt[n - 1] == Approx(std::sqrt(w2)).epsilon(kRootTol));
    CHECK(ws[n - 1] == Approx(std::pow(n * M_PI, 2) * scale).epsilon(kRootTol));
  }
}

TEST_CASE(
    "One beam element gives the exact Euler-Bernoulli and Timoshenko cantilever tip "
    "deflections, axial stretch and twist in any orientation") {
  constexpr double kExact = 1e-10;  // a 12-DOF linear solve
  const Eigen::Vector3d dir(1.0, 2.0, 2.0), v(0.3, -1.0, 0.4);
  for (double K : {0.0, 0.75}) {
    Bar bar;
    bar.r = 0.05;
    bar.K = K;
    FeModel m = beamLine(bar, 1, dir, v, true, 2.0);
    fix(m, 1, 123456);
    const FeAssembly a(m);
    // Tip loads in the element frame (the node's CD system): P_y, P_z, axial N, torque T.
    const double P = 1000.0, N = 5e4, T = 300.0;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(a.dofs().dofCount());
    f[a.dofs().dof(2, 1)] = N;
    f[a.dofs().dof(2, 2)] = P;
    f[a.dofs().dof(2, 3)] = P;
    f[a.dofs().dof(2, 4)] = T;
    const Eigen::MatrixXd Kf = Eigen::MatrixXd(a.freeStiffness());
    const Eigen::VectorXd u = a.expand(Kf.ldlt().solve(a.toFreeLoad(f)));
    const double L = bar.L, E = bar.E, G = bar.G(), A = bar.A();
    const double I1 = 2.0 * bar.I(), I2 = bar.I();
    const double shear = K > 0 ? P * L / (K * A * G) : 0.0;
    CHECK(u[a.dofs().dof(2, 2)] == Approx(P * L * L * L / (3 * E * I1) + shear).epsilon(kExact));
    CHECK(u[a.dofs().dof(2, 3)] == Approx(P * L * L * L / (3 * E * I2) + shear).epsilon(kExact));
    // Rotations: θz = +P L²/(2EI1) for +y load; θy = −P L²/(2EI2) for +z load.
    CHECK(u[a.dofs().dof(2, 6)] == Approx(P * L * L / (2 * E * I1)).epsilon(kExact));
    CHECK(u[a.dofs().dof(2, 5)] == Approx(-P * L * L / (2 * E * I2)).epsilon(kExact));
    CHECK(u[a.dofs().dof(2, 1)] == Approx(N * L / (E * A)).epsilon(kExact));
    CHECK(u[a.dofs().dof(2, 4)] == Approx(T * L / (G * 2 * bar.I())).epsilon(kExact));
  }
}

TEST_CASE(
    "Beam cantilever and free-free frequencies converge to the exact Rayleigh and "
    "Timoshenko beam, at fourth order without shear and second order with shear",
    "[validation]") {
  // Each halving of h cuts the error by 2^p. Without shear flexibility the element is the
  // cubic Hermite beam with consistent mass: p = 4. With shear (Φ > 0) the two-node element
  // has constant shear strain per element (the same as Nastran's CBAR), so p = 2 once the mesh
  // resolves the mode; the order is measured on the last halving.
  struct Case {
    const char* name;
    BeamEnd a, b;
    double r, K;
    int n0;
    double min_order, finest_tol;
  };
  const Case cases[] = {
      {"slender cantilever (K = 0)", BeamEnd::kClamped, BeamEnd::kFree, 0.01, 0, 2, 3.6, 2e-4},
      {"slender free-free (K = 0)", BeamEnd::kFree, BeamEnd::kFree, 0.01, 0, 2, 3.6, 2e-4},
      {"thick cantilever (Timoshenko)", BeamEnd::kClamped, BeamEnd::kFree, 0.1, 0.9, 8, 1.8, 2e-3},
      {"thick free-free (Timoshenko)", BeamEnd::kFree, BeamEnd::kFree, 0.1, 0.9, 8, 1.8, 2e-3}};
  const Eigen::Vector3d dir(1.0, -0.5, 0.25), v(0.0, 0.0, 1.0);
  for (const Case& c : cases) {
    Bar bar;
    bar.r = c.r;
    bar.K = c.K;
    const auto exact = timoshenkoFrequencies(bar.section(), bar.L, c.a, c.b, 3);
    REQUIRE(exact.size() == 3);
    const bool free_free = c.a == BeamEnd::kFree;
    std::vector<std::array<double, 3>> err;
    for (int n = c.n0; n <= 8 * c.n0; n *= 2) {
      FeModel m = beamLine(bar, n, dir, v, true);
      restrictToPlane1(m);
      if (!free_free) fix(m, 1, 26);
      const Eigen::VectorXd w = frequenciesRadS(FeAssembly(m));
      const int first = free_free ? 2 : 0;  // translation and rotation in the plane
      if (free_free) CHECK(w[1] < 1e-4 * exact[0]);
      std::array<double, 3> e;
      for (int k = 0; k < 3; ++k)
        e[k] = std::abs(w[first + k] / exact[k] - 1.0);
      err.push_back(e);
    }
    for (int k = 0; k < 3; ++k) {
      INFO(c.name << ", mode " << k + 1 << ", relative errors for n = " << c.n0 << " x 1, 2, 4, 8: "
                  << err[0][k] << " " << err[1][k] << " " << err[2][k] << " " << err[3][k]);
      CHECK(err[3][k] < c.finest_tol);
      CHECK(err[3][k] < err[2][k]);
      CHECK(err[2][k] < err[1][k]);
      CHECK(observedOrder(err[2][k], err[3][k]) > c.min_order);
    }
  }
}

TEST_CASE(
    "The orientation vector v puts I1 into the element x-y plane: with I1 = 4 I2 the "
    "lowest cantilever mode moves along the element z axis") {
  // Rotary inertia ρI differs between the planes: (r·k)² ~ 4e-4 off the exact ratio 2.
  constexpr double kRatioTol = 1e-3;
  Bar bar;
  FeModel m = beamLine(bar, 8, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), false, 4.0);
  fix(m, 1, 123456);
  const FeAssembly a(m);
  const Eigen::MatrixXd K = Eigen::MatrixXd(a.freeStiffness()), M = Eigen::MatrixXd(a.freeMass());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
  const Eigen::VectorXd phi1 = a.expandModes(eig.eigenvectors().col(0));
  const Eigen::VectorXd phi2 = a.expandModes(eig.eigenvectors().col(1));
  const int tip = a.dofs().nodeIndex(9);
  const Eigen::Vector3d t1 = phi1.segment<3>(a.dofs().firstDof(tip));
  const Eigen::Vector3d t2 = phi2.segment<3>(a.dofs().firstDof(tip));
  CHECK(std::abs(t1.z()) > 1e6 * std::abs(t1.y()));  // mode 1: bending about y (I2), along z
  CHECK(std::abs(t2.y()) > 1e6 * std::abs(t2.z()));  // mode 2: bending about z (I1), along y
  CHECK(std::sqrt(eig.eigenvalues()[1] / eig.eigenvalues()[0]) == Approx(2.0).epsilon(kRatioTol));
}

TEST_CASE(
    "The beam consistent mass carries the exact rigid-body mass, first moment and "
    "rotary and torsional inertia") {
  constexpr double kTol = 1e-12;
  Bar bar;
  bar.r = 0.05;
  bar.K = 0.8;
  FeModel m = beamLine(bar, 3, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), false, 3.0);
  m.properties.at(1).nsm = 2.5;  // kg/m
  const FeAssembly a(m);
  const Eigen::MatrixXd R = a.rigidBodyModes();
  const Eigen::MatrixXd Mrb = R.transpose() * (a.mass() * R);
  const double L = bar.L, mu = bar.rho * bar.A() + 2.5;
  const double I1 = 3 * bar.I(), I2 = bar.I();
  CHECK(Mrb(0, 0) == Approx(mu * L).epsilon(kTol));
  CHECK(Mrb(1, 5) == Approx(mu * L * L / 2).epsilon(kTol));  // m x_c, y force from θz
  CHECK(Mrb(3, 3) == Approx(bar.rho * (I1 + I2) * L).epsilon(kTol));
  CHECK(Mrb(5, 5) == Approx(mu * L * L * L / 3 + bar.rho * I1 * L).epsilon(kTol));
  CHECK(Mrb(4, 4) == Approx(mu * L * L * L / 3 + bar.rho * I2 * L).epsilon(kTol));
}

TEST_CASE(
    "Euler-Bernoulli is the limit K -> infinity of the Timoshenko beam, as K = 0 means "
    "in Nastran") {
  constexpr double kLimitTol = 1e-7;  // Φ ~ 1e-8 at K = 1e6
  Bar eb, timo;
  eb.r = timo.r = 0.05;
  timo.K = 1e6;
  FeModel a = beamLine(eb, 4, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), false);
  FeModel b = beamLine(timo, 4, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), false);
  fix(a, 1, 123456);
  fix(b, 1, 123456);
  const Eigen::VectorXd wa = frequenciesRadS(FeAssembly(a)), wb = frequenciesRadS(FeAssembly(b));
  for (int k = 0; k < 6; ++k)
    CHECK(wb[k] == Approx(wa[k]).epsilon(kLimitTol));
}

TEST_CASE("A beam whose orientation vector is parallel to its axis is refused") {
  Bar bar;
  FeModel m = beamLine(bar, 1, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), false);
  m.elements.begin()->second.orientation_basic = Eigen::Vector3d(2.0, 0.0, 0.0);
  m.elements.begin()->second.where = {"bar.bdf", 17, 0};
  try {
    FeAssembly a(m);
    FAIL("accepted");
  } catch (const ftb::InputError& e) {
    CHECK(e.subject() == "CBAR 100");
    CHECK(e.where().line == 17);
  }
}

namespace {

// Static displacement of the free system under the full load vector f.
Eigen::VectorXd staticDisplacement(const FeAssembly& a, const Eigen::VectorXd& f) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(a.freeStiffness());
  return a.expand(K.ldlt().solve(a.toFreeLoad(f)));
}

// Linearised buckling K φ = λ (−K_G) φ on the free DOFs, K_G that of the displacement u_full.
// K is positive definite, −K_G is not: solve (−K_G) φ = μ K φ and return λ = 1/μ for μ > 0,
// ascending, with the eigenvectors (free DOFs) in the same order.
struct Buckling {
  std::vector<double> lambda;
  Eigen::MatrixXd modes;
};
Buckling buckling(const FeAssembly& a, const Eigen::VectorXd& u_full) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(a.freeStiffness());
  const Eigen::MatrixXd KG = Eigen::MatrixXd(a.toFree(a.geometricStiffness(u_full)));
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(-KG, K);
  const Eigen::VectorXd& mu = eig.eigenvalues();
  Buckling b;
  std::vector<Eigen::VectorXd> cols;
  for (Eigen::Index k = mu.size() - 1; k >= 0 && mu[k] > 0.0; --k) {
    b.lambda.push_back(1.0 / mu[k]);
    cols.push_back(eig.eigenvectors().col(k));
  }
  b.modes.resize(K.rows(), static_cast<Eigen::Index>(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k)
    b.modes.col(static_cast<Eigen::Index>(k)) = cols[k];
  return b;
}

// A beam of I1 = 2.5 I2 (the two bending planes clearly apart) along an oblique axis, with an
// oblique orientation vector, so that a wrong frame, plane or sign in K_G shows.
constexpr double kPlaneRatio = 2.5;
const Eigen::Vector3d kObliqueAxis(1.0, 2.0, 2.0);
const Eigen::Vector3d kObliqueV(0.3, -1.0, 0.4);

// A pinned-pinned column of n elements (I1 = 2.5 I2, oblique) in element displacement frames
// (CD components 1 axial, 2 y, 3 z, 4 twist): GA holds 1234, GB 23.
FeModel pinnedColumn(const Bar& bar, int n) {
  FeModel m = beamLine(bar, n, kObliqueAxis, kObliqueV, true, kPlaneRatio);
  fix(m, 1, 1234);
  fix(m, n + 1, 23);
  return m;
}

// Static displacement under an axial force P (tension positive) at node `tip` of a column in
// element frames.
Eigen::VectorXd axialTipLoad(const FeAssembly& a, Id tip, double P) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(a.dofs().dofCount());
  f[a.dofs().dof(tip, 1)] = P;
  return staticDisplacement(a, f);
}

}  // namespace

TEST_CASE(
    "A cantilever beam column buckles at the Euler load pi^2 EI over 4 L^2 in both bending "
    "planes, converging at fourth order") {
  // Hermite cubics with the consistent K_G: the Rayleigh-Ritz eigenvalue error is O(h⁴)
  // (5e-4, 3e-5, 2e-6, 1.3e-7 for n = 2..16); the bar at 16 elements is 1e-4.
  constexpr double kFinestTol = 1e-4;
  constexpr double kMinOrder = 3.8;
  constexpr double kForceTol = 1e-9;  // the axial force of a linear solve
  Bar bar;
  const double EI2 = bar.E * bar.I();
  const double P2 = M_PI * M_PI * EI2 / (4 * bar.L * bar.L), P1 = kPlaneRatio * P2;
  const Eigen::Vector3d ex = kObliqueAxis.normalized();
  const Eigen::Vector3d ez = ex.cross(kObliqueV).normalized(), ey = ez.cross(ex);
  std::vector<double> e1, e2;
  for (int n = 2; n <= 16; n *= 2) {
    FeModel m = beamLine(bar, n, kObliqueAxis, kObliqueV, false, kPlaneRatio);
    fix(m, 1, 123456);
    const FeAssembly a(m);
    // Unit compressive dead load at the tip, along the axis (basic components: CD = basic).
    Eigen::VectorXd f = Eigen::VectorXd::Zero(a.dofs().dofCount());
    for (int c = 0; c < 3; ++c)
      f[a.dofs().dof(n + 1, c + 1)] = -ex[c];
    const Eigen::VectorXd u = staticDisplacement(a, f);
    BeamElement::Vector12 ue;
    for (int i = 0; i < n; ++i) {
      a.beamDisplacements(i, u, ue);
      CHECK(a.beams()[i].axialForce(ue) == Approx(-1.0).epsilon(kForceTol));
      CHECK(a.beams()[i].localEndForces(ue)[6] == Approx(-1.0).epsilon(kForceTol));
    }
    const Buckling b = buckling(a, u);
    REQUIRE(b.lambda.size() >= 2);
    e2.push_back(std::abs(b.lambda[0] / P2 - 1.0));
    e1.push_back(std::abs(b.lambda[1] / P1 - 1.0));
    // The first mode bends about the element y axis (I2): the tip moves along element z.
    const Eigen::VectorXd phi = a.expandModes(b.modes.col(0));
    const Eigen::Vector3d tip = phi.segment<3>(a.dofs().firstDof(a.dofs().nodeIndex(n + 1)));
    CHECK(std::abs(tip.dot(ez)) > 1e6 * std::abs(tip.dot(ey)));
  }
  INFO("plane 2 errors (n = 2, 4, 8, 16): " << e2[0] << " " << e2[1] << " " << e2[2] << " "
                                            << e2[3]);
  INFO("plane 1 errors (n = 2, 4, 8, 16): " << e1[0] << " " << e1[1] << " " << e1[2] << " "
                                            << e1[3]);
  CHECK(e2[3] < kFinestTol);
  CHECK(e1[3] < kFinestTol);
  for (size_t k = 0; k + 1 < e2.size(); ++k) {
    CHECK(observedOrder(e2[k], e2[k + 1]) > kMinOrder);
    CHECK(observedOrder(e1[k], e1[k + 1]) > kMinOrder);
  }
}

TEST_CASE(
    "A pinned-pinned column buckles at pi^2 EI over L^2 in both planes and twists at the "
    "Wagner load GJ A over (I1 + I2), in element displacement frames") {
  constexpr double kFinestTol = 1e-5;  // O(h⁴): 2e-6 at 16 elements
  // Torsion: K and K_G of the twist are both ∝ [1 −1; −1 1] per element, so the torsional
  // buckling load is exact on any mesh: rounding only.
  constexpr double kWagnerTol = 1e-9;
  Bar bar;
  const int n = 16;
  const FeAssembly a(pinnedColumn(bar, n));
  const Buckling b = buckling(a, axialTipLoad(a, n + 1, -1.0));
  REQUIRE(b.lambda.size() >= 2);
  const double P2 = M_PI * M_PI * bar.E * bar.I() / (bar.L * bar.L);
  CHECK(b.lambda[0] == Approx(P2).epsilon(kFinestTol));
  CHECK(b.lambda[1] == Approx(kPlaneRatio * P2).epsilon(kFinestTol));
  // The torsional modes: eigenvectors with (almost) only twist components.
  const double A = bar.A(), Ip = (1 + kPlaneRatio) * bar.I(), GJ = bar.G() * 2 * bar.I();
  int twist_modes = 0;
  for (size_t k = 0; k < b.lambda.size(); ++k) {
    const Eigen::VectorXd phi = a.expandModes(b.modes.col(static_cast<Eigen::Index>(k)));
    double twist = 0.0;
    for (Id node = 1; node <= n + 1; ++node)
      twist += std::pow(phi[a.dofs().dof(node, 4)], 2);
    if (twist < 0.999 * phi.squaredNorm()) continue;
    ++twist_modes;
    CHECK(b.lambda[k] == Approx(GJ * A / Ip).epsilon(kWagnerTol));
  }
  CHECK(twist_modes == n);  // node 1 holds the twist; the other n twists all buckle together
}

TEST_CASE(
    "A thick Timoshenko column converges to Engesser's buckling load, the shear-consistent "
    "geometric stiffness") {
  // P_E/(κGA) = 0.07 here. Two-node Timoshenko elements converge at second order in h (8e-4,
  // 2e-4, 5e-5 for n = 8, 16, 32); the Euler-Bernoulli K_G on these elements would settle 9e-4
  // below the Engesser load instead.
  constexpr double kFinestTol = 1e-4;
  constexpr double kMinOrder = 1.8;
  Bar bar;
  bar.r = 0.1;
  bar.K = 0.9;
  const double PE = M_PI * M_PI * bar.E * bar.I() / (bar.L * bar.L);
  const double kGA = bar.K * bar.G() * bar.A();
  const double engesser = PE / (1 + PE / kGA);
  std::vector<double> err;
  for (int n = 8; n <= 32; n *= 2) {
    FeModel m = beamLine(bar, n, kObliqueAxis, kObliqueV, true);
    restrictToPlane1(m);  // plane 1 only: v, θz free
    fix(m, 1, 2);
    fix(m, n + 1, 2);
    // The axial DOFs are held by restrictToPlane1: give the field its compression directly,
    // u_axial(x) = −P x/(EA) with P = 1.
    const FeAssembly a(m);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(a.dofs().dofCount());
    for (int i = 0; i <= n; ++i)
      u[a.dofs().dof(i + 1, 1)] = -(bar.L * i / n) / (bar.E * bar.A());
    const Buckling b = buckling(a, u);
    REQUIRE(!b.lambda.empty());
    err.push_back(std::abs(b.lambda[0] / engesser - 1.0));
  }
  INFO("relative errors for n = 8, 16, 32: " << err[0] << " " << err[1] << " " << err[2]);
  CHECK(err[2] < kFinestTol);
  CHECK(observedOrder(err[1], err[2]) > kMinOrder);
  // And a real shear effect: Engesser's load is 7 % below Euler's.
  CHECK(engesser < 0.95 * PE);
}

TEST_CASE(
    "Tension stiffens the first bending modes of a pinned-pinned beam as the closed form of "
    "the taut Rayleigh beam says, in both planes") {
  // ω² = (EI k⁴ + N k²) / (ρA + ρI k²), k = π/L: w = sin kx, ψ = w' is exact for the pinned
  // Rayleigh beam (Euler–Bernoulli with the rotary inertia the consistent mass carries, ρI k² ~
  // 2.5e-4 of ρA here). Hermite elements: error of ω² O(h⁴), 2e-6 at 16 elements.
  constexpr double kFreqTol = 1e-5;
  Bar bar;
  const int n = 16;
  const FeAssembly a(pinnedColumn(bar, n));
  const double k = M_PI / bar.L, EI2 = bar.E * bar.I(), EI1 = kPlaneRatio * EI2;
  const double N = 2.0 * EI2 * k * k;  // doubles the plane-2 bending stiffness
  const Eigen::VectorXd u = axialTipLoad(a, n + 1, N);
  const Eigen::MatrixXd K = Eigen::MatrixXd(a.freeStiffness());
  const Eigen::MatrixXd KG = Eigen::MatrixXd(a.toFree(a.geometricStiffness(u)));
  const Eigen::MatrixXd M = Eigen::MatrixXd(a.freeMass());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> taut(K + KG, M,
                                                                       Eigen::EigenvaluesOnly);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> slack(K, M,
                                                                        Eigen::EigenvaluesOnly);
  const double rhoA = bar.rho * bar.A(), rhoI2 = bar.rho * bar.I(), rhoI1 = kPlaneRatio * rhoI2;
  const double w2_plane2 = (EI2 * std::pow(k, 4) + N * k * k) / (rhoA + rhoI2 * k * k);
  const double w2_plane1 = (EI1 * std::pow(k, 4) + N * k * k) / (rhoA + rhoI1 * k * k);
  CHECK(taut.eigenvalues()[0] == Approx(w2_plane2).epsilon(kFreqTol));
  CHECK(taut.eigenvalues()[1] == Approx(w2_plane1).epsilon(kFreqTol));
  // Without the tension: a third of it in plane 2.
  CHECK(slack.eigenvalues()[0] ==
        Approx(EI2 * std::pow(k, 4) / (rhoA + rhoI2 * k * k)).epsilon(kFreqTol));
  CHECK(taut.eigenvalues()[0] > 2.9 * slack.eigenvalues()[0]);
}

TEST_CASE(
    "The assembled K_G of an axial stretch is the axial force times each beam's unit K_G in "
    "the nodal frames, and rigid-body motions carry no axial force") {
  constexpr double kSameSumTol = 1e-12;  // the same products, scattered: rounding only
  // N of a rigid motion: rounding of EA/L · (u_B − u_A) against EA/L · |u|.
  constexpr double kRigidTol = 1e-12;
  Bar bar;
  const int n = 3;
  FeModel m = beamLine(bar, n, kObliqueAxis, kObliqueV, false, kPlaneRatio);
  // Two nodes with their own displacement systems (not the element frame).
  const Eigen::Matrix3d R1 =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R2 =
      Eigen::AngleAxisd(-1.1, Eigen::Vector3d(-2, 1, 0.5).normalized()).toRotationMatrix();
  m.nodes.at(2).cd = 7;
  m.nodes.at(2).cd_axes = R1;
  m.nodes.at(4).cd = 8;
  m.nodes.at(4).cd_axes = R2;
  const FeAssembly a(m);
  const DofMap& d = a.dofs();
  REQUIRE(d.hasNodalFrames());
  // u = ε s e_x (s the arc length), in each node's CD components: u_cd = Aᵀ u_basic.
  const double eps = 1e-4;
  const Eigen::Vector3d ex = kObliqueAxis.normalized();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(d.dofCount());
  for (int k = 0; k < d.nodeCount(); ++k)
    u.segment<3>(d.firstDof(k)) = d.nodeAxes(k).transpose() * (eps * d.position(k).dot(ex) * ex);
  const double N = bar.E * bar.A() * eps;
  // A second, dense assembly: F_iᵀ (N K_G,i(1)) F_i at the beam's DOFs.
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(d.dofCount(), d.dofCount());
  BeamElement::Vector12 ue;
  for (int i = 0; i < n; ++i) {
    const BeamElement& e = a.beams()[i];
    a.beamDisplacements(i, u, ue);
    CHECK(e.axialForce(ue) == Approx(N).epsilon(kSameSumTol));
    BeamElement::Matrix12 kg1, kgN, F = BeamElement::Matrix12::Zero();
    e.geometricStiffness(1.0, kg1);
    e.geometricStiffness(N, kgN);
    CHECK((kgN - N * kg1).norm() <= kSameSumTol * kgN.norm());
    const int* dofs = a.beamDofs(i);
    for (int node = 0; node < 2; ++node)
      for (int h = 0; h < 2; ++h)
        F.block<3, 3>(6 * node + 3 * h, 6 * node + 3 * h) = d.nodeAxes(d.nodeOfDof(dofs[6 * node]));
    const BeamElement::Matrix12 ke = F.transpose() * (N * kg1) * F;
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c)
        expected(dofs[r], dofs[c]) += ke(r, c);
  }
  const Eigen::MatrixXd assembled = Eigen::MatrixXd(a.geometricStiffness(u));
  REQUIRE(expected.norm() > 0.0);
  CHECK((assembled - expected).norm() <= kSameSumTol * expected.norm());
  // The solids-only overload leaves the beams out.
  CHECK(Eigen::MatrixXd(a.geometricStiffness(std::vector<SolidElement::StressSet>{})).norm() ==
        0.0);
  // Rigid-body motions (about an off-axis point): no axial force, no K_G.
  const Eigen::MatrixXd rb = a.rigidBodyModes(Eigen::Vector3d(0.3, -0.2, 0.5));
  for (int c = 0; c < 6; ++c) {
    INFO("rigid-body mode " << c);
    for (int i = 0; i < n; ++i) {
      a.beamDisplacements(i, rb.col(c), ue);
      const double scale = bar.E * bar.A() / a.beams()[i].length() * ue.head<3>().norm();
      CHECK(std::abs(a.beams()[i].axialForce(ue)) <= kRigidTol * scale);
    }
    CHECK(Eigen::MatrixXd(a.geometricStiffness(Eigen::VectorXd(rb.col(c)))).norm() <=
          kRigidTol * expected.norm() / eps);
  }
}
