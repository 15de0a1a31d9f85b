// BeamElement — the 3D two-node beam of CBAR/CBEAM (PBAR, PBARL, PBEAM section constants).
//
// Element frame (Nastran QRG, CBAR "element coordinate system"): x from GA to GB; the
// orientation vector v (from X1..X3 or from node G0 − GA) lies in the x-y plane (plane 1);
// z = x × v / |x × v|, y = z × x. Plane 1 (x-y) bends about z with I1, plane 2 (x-z) bends about
// y with I2; the shear areas are K1·A (plane 1, shear in y) and K2·A (plane 2, shear in z).
//
// Stiffness: exact two-node Timoshenko beam (Przemieniecki, "Theory of Matrix Structural
// Analysis", 1968, §5.6): axial EA/L, torsion GJ/L and per bending plane
//   k = E I / ((1+Φ) L³) [12, 6L, −12, 6L; 6L, (4+Φ)L², −6L, (2−Φ)L²; ...],
//   Φ = 12 E I / (K A G L²).
// K1 or K2 = 0 (Nastran: blank/0 means "shear flexibility zero", i.e. infinite shear
// stiffness) gives Φ = 0, the Euler–Bernoulli beam; K → ∞ has the same limit.
// Consistent mass: ∫ (ρA + nsm) N_wᵀN_w + ρ I N_θᵀN_θ dx with the interdependent (shear-
// dependent) interpolation functions of the same exact Timoshenko element (Friedman & Kosmatka,
// Comput. Struct. 47(3), 1993, eqs. 9–10), i.e. translational *and* rotary inertia; axial
// (ρA+nsm)L/6 [2 1; 1 2]; torsion ρ(I1+I2)L/6 [2 1; 1 2] (polar moment of the section).
// Integrated with 4-point Gauss (the integrands are polynomials of degree ≤ 6: exact).
// I12 ≠ 0 (unsymmetric sections) and end offsets are not supported.
//
// Geometric stiffness (stress stiffening, linearised buckling) of a constant axial force N
// (tension positive), N = EA (u_x,B − u_x,A) / L in the element frame: the second variation of
//   ½∫ N (v'² + w'²) dx + ½∫ N r₀² θx'² dx,   r₀² = (I1 + I2) / A,
// with the element's own interpolation (Przemieniecki 1968, ch. 15; Cook, Malkus, Plesha & Witt,
// "Concepts and Applications of Finite Element Analysis", 4th ed., 2002, ch. 18). Per bending
// plane, DOFs (w1, ψ1, w2, ψ2) as in the stiffness (plane 1: v, θz; plane 2: w, −θy, because
// θy = −w'), the Euler–Bernoulli (cubic Hermite, Φ = 0) matrix is
//   k_G = N / (30 L) [36, 3L, −36, 3L; 3L, 4L², −3L, −L²; −36, −3L, 36, −3L; 3L, −L², −3L, 4L²].
// For Φ > 0 the same interdependent (shear-dependent) interpolation as the mass is used,
//   k_G = N / (30 L (1+Φ)²) [a, 3L, −a, 3L; 3L, b L², −3L, −c L²; −a, −3L, a, −3L;
//                            3L, −c L², −3L, b L²],
//   a = 36 + 60Φ + 30Φ², b = 4 + 5Φ + 5Φ²/2, c = 1 + 5Φ + 5Φ²/2,
// which is the matrix above at Φ = 0. The shear correction is of first order in the element's Φ
// (a = 36 − 12Φ + O(Φ²) after dividing by (1+Φ)²), and Φ grows as 1/h² under refinement, so the
// Euler–Bernoulli k_G on Timoshenko elements does not converge to the Timoshenko column: for a
// pinned column with P_E/(κGA) = 0.1 it settles 0.16 % (at 0.49: 2.2 %) below Engesser's load
// P_E / (1 + P_E/(κGA)), to which this k_G converges (that error of the Euler–Bernoulli k_G is
// second order in P_E/(κGA): negligible for slender members, not for stubby ones).
// On the twist θx (linear interpolation) the Wagner term of a doubly symmetric section (shear
// centre = centroid): N (I1 + I2) / (A L) [1, −1; −1, 1]. Tension (N > 0) stiffens bending and
// torsion, compression softens them: K + k_G(−P) is singular at the Euler load (π²EI/(4L²) for a
// cantilever column). The axial (u_x) rows are zero: the string term ½∫ N u'² dx of the Green–
// Lagrange strain is N/(EA) — of the order of the axial strain — relative to EA/L, dropped as in
// classical beam-column theory (the solids' K_G keeps its counterpart; a bar modelled by solids
// and by beams differs by that O(ε) amount in the axial direction only).
//
// DOF order: (u1 u2 u3 θ1 θ2 θ3) at GA, then at GB, basic axes.
#pragma once

#include <Eigen/Core>

#include "fe/fe_model.h"

namespace ftb::fe {

class BeamElement {
 public:
  using Matrix12 = Eigen::Matrix<double, 12, 12>;
  using Vector12 = Eigen::Matrix<double, 12, 1>;

  /// Throws ftb::InputError (element id, card, file:line) for a zero-length beam, v parallel to
  /// the axis, a non-positive A/I1/I2/J, or I12 ≠ 0.
  BeamElement(const Element& element, const Property& property, const Material& material,
              const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b,
              const Eigen::Vector3d& v_basic);

  Id id() const { return id_; }
  double length() const { return L_; }
  /// Rows: element x, y, z axes in basic coordinates (so v_element = R · v_basic).
  const Eigen::Matrix3d& rotation() const { return R_; }

  /// 12×12 stiffness in basic axes.
  void stiffness(Matrix12& K) const;
  /// 12×12 consistent mass in basic axes.
  void mass(Matrix12& M) const;
  /// The same two matrices in the element frame.
  void localStiffness(Matrix12& K) const;
  void localMass(Matrix12& M) const;
  /// Mass of the element: (ρA + nsm) L.
  double totalMass() const { return (rho_ * A_ + nsm_) * L_; }

  /// Nodal forces in the element frame that hold the element in the displaced state u_basic:
  /// f = K_local · T · u (T = blockdiag(R, R, R, R)).
  Vector12 localEndForces(const Vector12& u_basic) const;

  /// Axial force N = EA (u_x,B − u_x,A) / L of the displacement u_basic (tension positive;
  /// equals localEndForces(u_basic)[6]).
  double axialForce(const Vector12& u_basic) const { return axialForceRow().dot(u_basic); }
  /// The row a with N = a · u_basic (the axial force of many fields in one product).
  Eigen::Matrix<double, 1, 12> axialForceRow() const;
  /// 12×12 geometric stiffness of the axial force N (see above), basic axes.
  void geometricStiffness(double axial_force_N, Matrix12& K_G) const;
  /// The same in the element frame.
  void localGeometricStiffness(double axial_force_N, Matrix12& K_G) const;

 private:
  Id id_ = 0;
  double L_ = 0.0;
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  double E_ = 0.0, G_ = 0.0, rho_ = 0.0;
  double A_ = 0.0, I1_ = 0.0, I2_ = 0.0, J_ = 0.0, K1_ = 0.0, K2_ = 0.0, nsm_ = 0.0;
};

}  // namespace ftb::fe
