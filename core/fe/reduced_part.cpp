#include "fe/reduced_part.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "linalg/so3.h"

namespace ftb::fe {

const std::array<const char*, ReducedPart::kLoadCaseCount>& ReducedPart::loadCaseNames() {
  static const std::array<const char*, kLoadCaseCount> names = {
      "a0_x", "a0_y", "a0_z", "alpha_x", "alpha_y", "alpha_z",
      "w_xx", "w_yy", "w_zz", "w_xy",    "w_yz",    "w_zx"};
  return names;
}

Eigen::Matrix3d ReducedPart::Inertia::inertiaAboutCentre() const {
  // ∫ρ X̃ᵀX̃ = J_c + m c̃ᵀc̃ with c the centre of mass.
  const Eigen::Matrix3d cc = ftb::skew(centreOfMass());
  return inertia - mass * cc.transpose() * cc;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ReducedPart::surfaceStresses(
    const Eigen::VectorXd& r) const {
  const Eigen::VectorXd s = surface_stress * r;
  return Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>(s.data(), 6, s.size() / 6);
}

Eigen::VectorXd ReducedPart::frequenciesHz() const {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(stiffness, mass);
  Eigen::VectorXd f = es.eigenvalues();
  for (Eigen::Index k = 0; k < f.size(); ++k)
    f(k) = std::sqrt(std::max(f(k), 0.0)) / (2.0 * M_PI);
  return f;
}

double vonMises(const Eigen::Matrix<double, 6, 1>& s) {
  const double dxy = s(0) - s(1), dyz = s(1) - s(2), dzx = s(2) - s(0);
  return std::sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) +
                   3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

Eigen::Vector3d principalStresses(const Eigen::Matrix<double, 6, 1>& s) {
  Eigen::Matrix3d t;
  t << s(0), s(3), s(5), s(3), s(1), s(4), s(5), s(4), s(2);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(t, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d e = es.eigenvalues();  // ascending
  return {e(2), e(1), e(0)};
}

}  // namespace ftb::fe
