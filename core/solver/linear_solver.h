// LinearSolver — factorise-and-solve for the Newton matrix of DynamicSolver.
//
// The matrix is assembled densely (the reduced multibody systems are tens to a few hundred
// unknowns) and handed over whole; a sparse solver gathers its non-zeros through the structural
// pattern given to analyze(). Implementations allocate in analyze() only: factorize() and
// solveInPlace() run in the time-stepping loop.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

namespace ftb::mbs {

/// Every LinearSolver calls a matrix singular (factorize() false) when its smallest pivot is this
/// much smaller than its largest (KLU: rcond = min/max |U_ii|). One threshold for all, so the
/// redundancy check that a failed factorisation triggers does not depend on the solver chosen.
inline constexpr double kSingularPivotRatio = 1e-13;

/// The saddle-point structure of a Newton matrix [S B; C D]: S is n×n with diagonal blocks
/// `blocks` (offset, size) — one per body — and the last m rows/columns are the constraints.
struct KktStructure {
  int n = 0;
  int m = 0;
  std::vector<std::pair<int, int>> blocks;
};

class LinearSolver {
 public:
  enum class Kind { kAuto, kDense, kKlu, kBlockSchur };

  virtual ~LinearSolver() = default;
  virtual const char* name() const = 0;
  /// Prepare for matrices whose structural non-zeros are the non-zero entries of `pattern`,
  /// with the saddle-point structure `kkt`.
  virtual void analyze(const Eigen::MatrixXd& pattern, const KktStructure& kkt) = 0;
  /// Factorise A (same size and pattern). False when A is numerically singular.
  virtual bool factorize(const Eigen::MatrixXd& A) = 0;
  /// x ← A⁻¹ x with the last successful factorisation.
  virtual void solveInPlace(Eigen::Ref<Eigen::VectorXd> x) = 0;

  /// Dense LU with partial pivoting (Eigen).
  static std::unique_ptr<LinearSolver> denseLu();
  /// Sparse LU (SuiteSparse KLU), numeric refactorisation with the pivot order kept while it
  /// stays accurate.
  static std::unique_ptr<LinearSolver> klu();
  /// Block elimination for saddle-point matrices (Benzi, Golub & Liesen, Acta Numerica 14, 2005,
  /// §5): S is made block diagonal by merging bodies into groups — union-find over the
  /// structural non-zeros of S between rows of different bodies (a force element coupling two
  /// bodies, e.g. a gas force whose value depends on a crank joint) — so a group's rows are the
  /// union of its bodies' rows, not necessarily contiguous. Then S_g⁻¹ per group (Gauss–Jordan)
  /// and the Schur complement Z = D − C S⁻¹ B (m×m, dense LU); x₂ = Z⁻¹(b₂ − C S⁻¹ b₁),
  /// x₁ = S⁻¹(b₁ − B x₂). Exact for any pattern (only entries outside the pattern, which must
  /// be zero, are ignored); fast while the groups are small.
  static std::unique_ptr<LinearSolver> blockSchur();
  /// The solver measured fastest for this structure (see tests/benchmarks/README.md): block
  /// Schur when every group of coupled bodies is a single body (any size) or has at most 12
  /// DOFs (two rigid bodies, e.g. piston and crank coupled by a gas force); otherwise KLU.
  static Kind choose(const Eigen::MatrixXd& pattern, const KktStructure& kkt);
  static std::unique_ptr<LinearSolver> make(Kind kind);
};

}  // namespace ftb::mbs
