// Dense LU solver (Eigen PartialPivLU); see linear_solver.h.
#include <Eigen/LU>

#include "solver/linear_solver.h"

namespace ftb::mbs {

namespace {

class DenseLuSolver final : public LinearSolver {
 public:
  const char* name() const override { return "dense LU (Eigen)"; }
  void analyze(const Eigen::MatrixXd& pattern, const KktStructure&) override {
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(pattern.rows());
    work_.setZero(pattern.rows());
  }
  bool factorize(const Eigen::MatrixXd& A) override {
    lu_.compute(A);
    const auto d = lu_.matrixLU().diagonal().cwiseAbs();
    return d.minCoeff() > kSingularPivotRatio * d.maxCoeff() && std::isfinite(d.sum());
  }
  void solveInPlace(Eigen::Ref<Eigen::VectorXd> x) override {
    // P A = L U: x ← U⁻¹ L⁻¹ P x. The permutation goes into a preallocated vector: applied in
    // place, Eigen allocates a mask of visited entries on every call.
    work_.noalias() = lu_.permutationP() * x;
    lu_.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(work_);
    lu_.matrixLU().triangularView<Eigen::Upper>().solveInPlace(work_);
    x = work_;
  }

 private:
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd work_;
};

}  // namespace

std::unique_ptr<LinearSolver> LinearSolver::denseLu() {
  return std::make_unique<DenseLuSolver>();
}

}  // namespace ftb::mbs
