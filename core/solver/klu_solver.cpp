// Sparse LU solver (SuiteSparse KLU); see linear_solver.h.
#include <klu.h>

#include <cmath>
#include <vector>

#include "base/demand.h"
#include "solver/linear_solver.h"

namespace ftb::mbs {

namespace {

// klu_rcond (min/max |U_ii|) below this after a refactorisation with the old pivot order: the
// order no longer suits the values; factorise afresh with new pivoting.
constexpr double kRefactorRcond = 1e-10;

class KluSolver final : public LinearSolver {
 public:
  KluSolver() {
    klu_defaults(&common_);
    // The Newton matrices are scaled by construction (dynamic_solver.h); KLU's own row scaling
    // costs a pass per refactorisation and buys nothing here.
    common_.scale = 0;
  }
  ~KluSolver() override { release(); }
  const char* name() const override { return "sparse LU (SuiteSparse KLU)"; }

  void analyze(const Eigen::MatrixXd& pattern, const KktStructure&) override {
    release();
    n_ = static_cast<int>(pattern.rows());
    col_ptr_.assign(static_cast<size_t>(n_) + 1, 0);
    row_idx_.clear();
    for (int c = 0; c < n_; ++c) {
      for (int r = 0; r < n_; ++r)
        if (pattern(r, c) != 0.0) row_idx_.push_back(r);
      col_ptr_[static_cast<size_t>(c) + 1] = static_cast<int>(row_idx_.size());
    }
    values_.assign(row_idx_.size(), 0.0);
    symbolic_ = klu_analyze(n_, col_ptr_.data(), row_idx_.data(), &common_);
    FTB_DEMAND(symbolic_ != nullptr, "KLU symbolic analysis failed");
  }

  bool factorize(const Eigen::MatrixXd& A) override {
    for (int c = 0, k = 0; c < n_; ++c)
      for (int p = col_ptr_[static_cast<size_t>(c)]; p < col_ptr_[static_cast<size_t>(c) + 1];
           ++p, ++k)
        values_[static_cast<size_t>(k)] = A(row_idx_[static_cast<size_t>(p)], c);
    if (numeric_ &&
        klu_refactor(col_ptr_.data(), row_idx_.data(), values_.data(), symbolic_, numeric_,
                     &common_) &&
        klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > kRefactorRcond)
      return true;
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(col_ptr_.data(), row_idx_.data(), values_.data(), symbolic_, &common_);
    if (!numeric_) return false;
    return klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > kSingularPivotRatio &&
           std::isfinite(common_.rcond);
  }

  void solveInPlace(Eigen::Ref<Eigen::VectorXd> x) override {
    klu_solve(symbolic_, numeric_, n_, 1, x.data(), &common_);
  }

 private:
  void release() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int n_ = 0;
  std::vector<int> col_ptr_, row_idx_;
  std::vector<double> values_;
};

}  // namespace

std::unique_ptr<LinearSolver> LinearSolver::klu() {
  return std::make_unique<KluSolver>();
}

}  // namespace ftb::mbs
