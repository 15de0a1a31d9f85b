#include "fe/beam_element.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "base/input_error.h"

namespace ftb::fe {
namespace {

using Matrix4 = Eigen::Matrix4d;

// One bending plane of the exact Timoshenko element, DOFs (w1, ψ1, w2, ψ2) with ψ the bending
// rotation that equals dw/dx when Φ = 0 (plane 1: w = v, ψ = θz; plane 2: w = w, ψ = −θy).
Matrix4 bendingStiffness(double EI, double L, double phi) {
  Matrix4 k;
  const double L2 = L * L;
  k << 12, 6 * L, -12, 6 * L,                         //
      6 * L, (4 + phi) * L2, -6 * L, (2 - phi) * L2,  //
      -12, -6 * L, 12, -6 * L,                        //
      6 * L, (2 - phi) * L2, -6 * L, (4 + phi) * L2;
  return k * (EI / ((1 + phi) * L2 * L));
}

// ∫ μ N_wᵀN_w + ρI N_ψᵀN_ψ dx with the interdependent interpolation (Friedman & Kosmatka 1993).
Matrix4 bendingMass(double mu, double rhoI, double L, double phi) {
  // 4-point Gauss–Legendre on [0, 1]: exact for the degree-6 integrands.
  const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                        0.9305681557970263};
  const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                        0.1739274225687269};
  const double c = 1.0 / (1.0 + phi);
  Matrix4 m = Matrix4::Zero();
  for (int k = 0; k < 4; ++k) {
    const double x = gx[k], x2 = x * x, x3 = x2 * x;
    Eigen::Vector4d Nw, Np;
    Nw << c * (2 * x3 - 3 * x2 - phi * x + 1 + phi),
        c * L * (x3 - (2 + phi / 2) * x2 + (1 + phi / 2) * x), c * (-2 * x3 + 3 * x2 + phi * x),
        c * L * (x3 - (1 - phi / 2) * x2 - (phi / 2) * x);
    Np << c * 6 * (x2 - x) / L, c * (3 * x2 - (4 + phi) * x + 1 + phi), -c * 6 * (x2 - x) / L,
        c * (3 * x2 - (2 - phi) * x);
    m += gw[k] * L * (mu * Nw * Nw.transpose() + rhoI * Np * Np.transpose());
  }
  return m;
}

// One bending plane of the geometric stiffness of N = 1: N ∫ N_w'ᵀ N_w' dx with the same
// interdependent interpolation as bendingMass (the Hermite cubic at Φ = 0).
Matrix4 bendingGeometricStiffness(double L, double phi) {
  const double a = 36 + 60 * phi + 30 * phi * phi;
  const double b = (4 + 5 * phi + 2.5 * phi * phi) * L * L;
  const double c = (1 + 5 * phi + 2.5 * phi * phi) * L * L;
  Matrix4 k;
  k << a, 3 * L, -a, 3 * L,   //
      3 * L, b, -3 * L, -c,   //
      -a, -3 * L, a, -3 * L,  //
      3 * L, -c, -3 * L, b;
  return k / (30 * L * (1 + phi) * (1 + phi));
}

// Place a plane's 4×4 matrix at local DOFs idx with rotation signs s.
void place(Eigen::Matrix<double, 12, 12>& K, const Matrix4& k, const int idx[4],
           const double s[4]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      K(idx[i], idx[j]) += s[i] * s[j] * k(i, j);
}

void placeTwoNode(Eigen::Matrix<double, 12, 12>& K, int a, int b, double k11, double k12) {
  K(a, a) += k11;
  K(b, b) += k11;
  K(a, b) += k12;
  K(b, a) += k12;
}

const int kPlane1[4] = {1, 5, 7, 11};  // v1, θz1, v2, θz2
const int kPlane2[4] = {2, 4, 8, 10};  // w1, θy1, w2, θy2
const double kSigns1[4] = {1, 1, 1, 1};
const double kSigns2[4] = {1, -1, 1, -1};  // ψ = −θy in the x-z plane

double shearParameter(double EI, double K, double A, double G, double L) {
  // Nastran: K blank/0 means no shear flexibility (Euler–Bernoulli).
  if (K <= 0.0) return 0.0;
  return 12.0 * EI / (K * A * G * L * L);
}

}  // namespace

BeamElement::BeamElement(const Element& element, const Property& property, const Material& material,
                         const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b,
                         const Eigen::Vector3d& v_basic)
    : id_(element.id),
      E_(material.E),
      G_(material.G),
      rho_(material.rho),
      A_(property.A),
      I1_(property.I1),
      I2_(property.I2),
      J_(property.J),
      K1_(property.K1),
      K2_(property.K2),
      nsm_(property.nsm) {
  const std::string card = element.card.empty() ? "CBAR" : element.card;
  const std::string subject = card + " " + std::to_string(element.id);
  auto fail = [&](const std::string& msg, const std::string& hint) {
    throw InputError(element.where, subject, msg, hint);
  };
  const Eigen::Vector3d axis = x_b - x_a;
  L_ = axis.norm();
  if (!(L_ > 0.0)) fail("zero-length beam: GA and GB coincide", "give two distinct grid points");
  const Eigen::Vector3d ex = axis / L_;
  const double v_norm = v_basic.norm();
  const Eigen::Vector3d z = ex.cross(v_basic);
  if (!(v_norm > 0.0) || z.norm() <= 1e-9 * v_norm)
    fail("the orientation vector v is zero or parallel to the beam axis GA→GB",
         "v (X1..X3 or G0) must point off the axis; it defines the element x-y plane");
  const Eigen::Vector3d ez = z.normalized();
  const Eigen::Vector3d ey = ez.cross(ex);
  R_.row(0) = ex.transpose();
  R_.row(1) = ey.transpose();
  R_.row(2) = ez.transpose();
  const std::string pcard = property.card.empty() ? "PBAR" : property.card;
  const std::string psubject = pcard + " " + std::to_string(property.id);
  if (!(A_ > 0.0) || !(I1_ > 0.0) || !(I2_ > 0.0) || !(J_ > 0.0)) {
    std::ostringstream msg;
    msg << "beam section constants must be positive (" << psubject << ": A = " << A_
        << ", I1 = " << I1_ << ", I2 = " << I2_ << ", J = " << J_ << ")";
    fail(msg.str(), "give A, I1, I2 and J on the property (" + psubject + ")");
  }
  if (std::abs(property.I12) > 1e-12 * std::sqrt(I1_ * I2_)) {
    fail("unsymmetric sections (I12 != 0 on " + psubject + ") are not supported",
         "orient the element along the section's principal axes (v) and set I12 = 0");
  }
  if (!(E_ > 0.0) || !(G_ > 0.0))
    fail("the beam material needs E > 0 and G > 0 (MAT1 " + std::to_string(material.id) + ")",
         "give E and G or nu on the MAT1");
}

void BeamElement::localStiffness(Matrix12& K) const {
  K.setZero();
  placeTwoNode(K, 0, 6, E_ * A_ / L_, -E_ * A_ / L_);
  placeTwoNode(K, 3, 9, G_ * J_ / L_, -G_ * J_ / L_);
  const double phi1 = shearParameter(E_ * I1_, K1_, A_, G_, L_);
  const double phi2 = shearParameter(E_ * I2_, K2_, A_, G_, L_);
  place(K, bendingStiffness(E_ * I1_, L_, phi1), kPlane1, kSigns1);
  place(K, bendingStiffness(E_ * I2_, L_, phi2), kPlane2, kSigns2);
}

void BeamElement::localMass(Matrix12& M) const {
  M.setZero();
  const double mu = rho_ * A_ + nsm_;
  placeTwoNode(M, 0, 6, mu * L_ / 3.0, mu * L_ / 6.0);
  const double ip = rho_ * (I1_ + I2_);
  placeTwoNode(M, 3, 9, ip * L_ / 3.0, ip * L_ / 6.0);
  const double phi1 = shearParameter(E_ * I1_, K1_, A_, G_, L_);
  const double phi2 = shearParameter(E_ * I2_, K2_, A_, G_, L_);
  place(M, bendingMass(mu, rho_ * I1_, L_, phi1), kPlane1, kSigns1);
  place(M, bendingMass(mu, rho_ * I2_, L_, phi2), kPlane2, kSigns2);
}

namespace {
Eigen::Matrix<double, 12, 12> blockRotation(const Eigen::Matrix3d& R) {
  Eigen::Matrix<double, 12, 12> T = Eigen::Matrix<double, 12, 12>::Zero();
  for (int b = 0; b < 4; ++b)
    T.block<3, 3>(3 * b, 3 * b) = R;
  return T;
}
}  // namespace

void BeamElement::stiffness(Matrix12& K) const {
  Matrix12 k;
  localStiffness(k);
  const Matrix12 T = blockRotation(R_);
  K.noalias() = T.transpose() * k * T;
}

void BeamElement::mass(Matrix12& M) const {
  Matrix12 m;
  localMass(m);
  const Matrix12 T = blockRotation(R_);
  M.noalias() = T.transpose() * m * T;
}

Eigen::Matrix<double, 1, 12> BeamElement::axialForceRow() const {
  // N = EA/L · e_x · (u_B − u_A): only the translations enter.
  Eigen::Matrix<double, 1, 12> a = Eigen::Matrix<double, 1, 12>::Zero();
  const double k = E_ * A_ / L_;
  a.segment<3>(0) = -k * R_.row(0);
  a.segment<3>(6) = k * R_.row(0);
  return a;
}

void BeamElement::localGeometricStiffness(double axial_force_N, Matrix12& K_G) const {
  K_G.setZero();
  const double torsion = axial_force_N * (I1_ + I2_) / (A_ * L_);
  placeTwoNode(K_G, 3, 9, torsion, -torsion);
  const double phi1 = shearParameter(E_ * I1_, K1_, A_, G_, L_);
  const double phi2 = shearParameter(E_ * I2_, K2_, A_, G_, L_);
  place(K_G, axial_force_N * bendingGeometricStiffness(L_, phi1), kPlane1, kSigns1);
  place(K_G, axial_force_N * bendingGeometricStiffness(L_, phi2), kPlane2, kSigns2);
}

void BeamElement::geometricStiffness(double axial_force_N, Matrix12& K_G) const {
  Matrix12 k;
  localGeometricStiffness(axial_force_N, k);
  const Matrix12 T = blockRotation(R_);
  K_G.noalias() = T.transpose() * k * T;
}

BeamElement::Vector12 BeamElement::localEndForces(const Vector12& u_basic) const {
  Matrix12 k;
  localStiffness(k);
  return k * (blockRotation(R_) * u_basic);
}

}  // namespace ftb::fe
