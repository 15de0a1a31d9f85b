// Block-elimination solver for saddle-point Newton matrices; see linear_solver.h.
//
// Sizes here are small (6×6 body blocks, a few dozen constraints) and the solver runs several
// times per time step, so it avoids Eigen's general matrix kernels (which allocate blocking
// workspace and carry dispatch overhead at these sizes): plain loops on preallocated row-major
// storage, Gauss–Jordan inverses of the body blocks, and an in-place LU with partial pivoting
// of the Schur complement. Measured in tests/benchmarks/README.md.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "base/demand.h"
#include "solver/linear_solver.h"

namespace ftb::mbs {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// In-place LU with partial pivoting of a small dense row-major matrix (P Z = L U).
class SmallLu {
 public:
  void resize(int n) {
    lu_.setZero(n, n);
    perm_.resize(static_cast<size_t>(n));
  }
  RowMatrix& matrix() { return lu_; }

  bool factorize() {
    const int n = static_cast<int>(lu_.rows());
    double max_pivot = 0.0, min_pivot = INFINITY;
    for (int k = 0; k < n; ++k) {
      int p = k;
      double best = std::abs(lu_(k, k));
      for (int i = k + 1; i < n; ++i)
        if (std::abs(lu_(i, k)) > best) best = std::abs(lu_(i, k)), p = i;
      perm_[static_cast<size_t>(k)] = p;
      if (p != k) lu_.row(k).swap(lu_.row(p));
      const double pivot = lu_(k, k);
      max_pivot = std::max(max_pivot, std::abs(pivot));
      min_pivot = std::min(min_pivot, std::abs(pivot));
      if (pivot == 0.0 || !std::isfinite(pivot)) return false;
      const double inv = 1.0 / pivot;
      double* rk = &lu_(k, 0);
      for (int i = k + 1; i < n; ++i) {
        double* ri = &lu_(i, 0);
        const double l = ri[k] * inv;
        ri[k] = l;
        if (l != 0.0)
          for (int j = k + 1; j < n; ++j)
            ri[j] -= l * rk[j];
      }
    }
    return n == 0 || min_pivot > kSingularPivotRatio * max_pivot;
  }

  template <typename V>
  void solveInPlace(V& x) const {
    const int n = static_cast<int>(lu_.rows());
    for (int k = 0; k < n; ++k) {
      const int p = perm_[static_cast<size_t>(k)];
      if (p != k) std::swap(x[k], x[p]);
    }
    for (int i = 1; i < n; ++i) {
      double s = x[i];
      const double* ri = &lu_(i, 0);
      for (int j = 0; j < i; ++j)
        s -= ri[j] * x[j];
      x[i] = s;
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = x[i];
      const double* ri = &lu_(i, 0);
      for (int j = i + 1; j < n; ++j)
        s -= ri[j] * x[j];
      x[i] = s / ri[i];
    }
  }

 private:
  RowMatrix lu_;
  std::vector<int> perm_;
};

/// Gauss–Jordan inversion with partial pivoting of a small dense row-major d×d matrix `a`
/// (overwritten) into `inv`. False when singular to working precision.
bool invertSmall(int d, double* a, double* inv) {
  for (int i = 0; i < d * d; ++i)
    inv[i] = 0.0;
  for (int i = 0; i < d; ++i)
    inv[i * d + i] = 1.0;
  double max_pivot = 0.0;
  for (int k = 0; k < d; ++k) {
    int p = k;
    for (int i = k + 1; i < d; ++i)
      if (std::abs(a[i * d + k]) > std::abs(a[p * d + k])) p = i;
    if (p != k)
      for (int j = 0; j < d; ++j) {
        std::swap(a[k * d + j], a[p * d + j]);
        std::swap(inv[k * d + j], inv[p * d + j]);
      }
    const double pivot = a[k * d + k];
    if (!(std::abs(pivot) > kSingularPivotRatio * max_pivot) || !std::isfinite(pivot)) return false;
    max_pivot = std::max(max_pivot, std::abs(pivot));
    const double s = 1.0 / pivot;
    for (int j = 0; j < d; ++j) {
      a[k * d + j] *= s;
      inv[k * d + j] *= s;
    }
    for (int i = 0; i < d; ++i) {
      if (i == k) continue;
      const double f = a[i * d + k];
      if (f == 0.0) continue;
      for (int j = 0; j < d; ++j) {
        a[i * d + j] -= f * a[k * d + j];
        inv[i * d + j] -= f * inv[k * d + j];
      }
    }
  }
  return true;
}

class BlockSchurSolver final : public LinearSolver {
 public:
  const char* name() const override { return "block Schur complement (bodies, then constraints)"; }

  void analyze(const Eigen::MatrixXd& pattern, const KktStructure& kkt) override {
    kkt_ = kkt;
    const int n = kkt.n, m = kkt.m;
    blocks_.clear();
    for (const auto& b : kkt.blocks) {
      Block blk;
      blk.offset = b.first;
      blk.size = b.second;
      // The constraints that touch this body: their columns of B (rows of C) meet its rows.
      for (int k = 0; k < m; ++k)
        if (pattern.block(b.first, n + k, b.second, 1).cwiseAbs().sum() != 0.0 ||
            pattern.block(n + k, b.first, 1, b.second).cwiseAbs().sum() != 0.0)
          blk.cols.push_back(k);
      const size_t d = static_cast<size_t>(b.second), c = blk.cols.size();
      blk.S.assign(d * d, 0.0);
      blk.work.assign(d * d, 0.0);
      blk.Sinv.assign(d * d, 0.0);
      blk.B.assign(d * c, 0.0);
      blk.Y.assign(d * c, 0.0);
      blk.C.assign(c * d, 0.0);
      blk.CY.assign(c * c, 0.0);
      blk.t.assign(d, 0.0);
      blk.xc.assign(c, 0.0);
      blocks_.push_back(std::move(blk));
    }
    z_.resize(m);
    x2_.setZero(m);
  }

  bool factorize(const Eigen::MatrixXd& A) override {
    const int n = kkt_.n, m = kkt_.m;
    RowMatrix& Z = z_.matrix();
    Z = A.bottomRightCorner(m, m);
    for (Block& b : blocks_) {
      const int d = b.size;
      // The body block is often unchanged between factorisations (a rigid body's mass matrix in
      // the projection): keep its inverse then.
      bool same = b.valid;
      for (int i = 0; i < d && same; ++i)
        for (int j = 0; j < d; ++j)
          if (b.S[static_cast<size_t>(i * d + j)] != A(b.offset + i, b.offset + j)) {
            same = false;
            break;
          }
      if (!same) {
        for (int i = 0; i < d; ++i)
          for (int j = 0; j < d; ++j) {
            b.S[static_cast<size_t>(i * d + j)] = A(b.offset + i, b.offset + j);
            b.work[static_cast<size_t>(i * d + j)] = b.S[static_cast<size_t>(i * d + j)];
          }
        b.valid = invertSmall(d, b.work.data(), b.Sinv.data());
        if (!b.valid) return false;
      }
      if (d == 6)
        formSchurBlock<6>(b, A, n, Z);
      else
        formSchurBlock<Eigen::Dynamic>(b, A, n, Z);
    }
    return z_.factorize();
  }

  void solveInPlace(Eigen::Ref<Eigen::VectorXd> x) override {
    const int m = kkt_.m;
    x2_ = x.tail(m);
    for (Block& b : blocks_) {
      if (b.size == 6)
        forwardBlock<6>(b, x);
      else
        forwardBlock<Eigen::Dynamic>(b, x);
    }
    z_.solveInPlace(x2_);
    for (Block& b : blocks_) {
      if (b.size == 6)
        backBlock<6>(b, x);
      else
        backBlock<Eigen::Dynamic>(b, x);
    }
    x.tail(m) = x2_;
  }

 private:
  /// One body's diagonal block, row-major.
  struct Block {
    int offset = 0, size = 0;
    std::vector<int> cols;  ///< constraints touching this body
    std::vector<double> S, work, Sinv, B, Y, C, CY, t, xc;
    bool valid = false;  ///< Sinv is the inverse of S
  };

  // Row-major views of a block's buffers; D = 6 (rigid bodies) lets Eigen unroll the products.
  template <int D>
  using MatDD = Eigen::Matrix<double, D, D, Eigen::RowMajor>;
  template <int D>
  using MatDX = Eigen::Matrix<double, D, Eigen::Dynamic, Eigen::RowMajor>;
  template <int D>
  using MatXD = Eigen::Matrix<double, Eigen::Dynamic, D, Eigen::RowMajor>;
  template <int D>
  using VecD = Eigen::Matrix<double, D, 1>;

  /// Y = S⁻¹ B and C for the constraints touching the body, then Z −= C Y on their rows/columns.
  template <int D>
  static void formSchurBlock(Block& b, const Eigen::MatrixXd& A, int n, RowMatrix& Z) {
    const int d = b.size, c = static_cast<int>(b.cols.size());
    Eigen::Map<const MatDD<D>> Sinv(b.Sinv.data(), d, d);
    Eigen::Map<MatDX<D>> Bm(b.B.data(), d, c), Y(b.Y.data(), d, c);
    Eigen::Map<MatXD<D>> C(b.C.data(), c, d);
    Eigen::Map<RowMatrix> CY(b.CY.data(), c, c);
    for (int j = 0; j < c; ++j) {
      const int col = n + b.cols[static_cast<size_t>(j)];
      Bm.col(j) = A.block(b.offset, col, d, 1);
      C.row(j) = A.block(col, b.offset, 1, d);
    }
    Y.noalias() = Sinv.lazyProduct(Bm);
    CY.noalias() = C.lazyProduct(Y);
    for (int i = 0; i < c; ++i) {
      double* zi = &Z(b.cols[static_cast<size_t>(i)], 0);
      for (int j = 0; j < c; ++j)
        zi[b.cols[static_cast<size_t>(j)]] -= CY(i, j);
    }
  }

  /// t = S⁻¹ x_b; x₂ −= C t.
  template <int D>
  void forwardBlock(Block& b, const Eigen::Ref<Eigen::VectorXd>& x) {
    const int d = b.size, c = static_cast<int>(b.cols.size());
    Eigen::Map<const MatDD<D>> Sinv(b.Sinv.data(), d, d);
    Eigen::Map<const MatXD<D>> C(b.C.data(), c, d);
    Eigen::Map<VecD<D>> t(b.t.data(), d);
    Eigen::Map<Eigen::VectorXd> xc(b.xc.data(), c);
    t.noalias() = Sinv.lazyProduct(x.segment(b.offset, d));
    xc.noalias() = C.lazyProduct(t);
    for (int j = 0; j < c; ++j)
      x2_[b.cols[static_cast<size_t>(j)]] -= xc[j];
  }

  /// x_b = t − Y x₂ (on the body's constraints).
  template <int D>
  void backBlock(Block& b, Eigen::Ref<Eigen::VectorXd> x) {
    const int d = b.size, c = static_cast<int>(b.cols.size());
    Eigen::Map<const MatDX<D>> Y(b.Y.data(), d, c);
    Eigen::Map<const VecD<D>> t(b.t.data(), d);
    Eigen::Map<Eigen::VectorXd> xc(b.xc.data(), c);
    for (int j = 0; j < c; ++j)
      xc[j] = x2_[b.cols[static_cast<size_t>(j)]];
    x.segment(b.offset, d).noalias() = t - Y.lazyProduct(xc);
  }
  KktStructure kkt_;
  std::vector<Block> blocks_;
  SmallLu z_;
  Eigen::VectorXd x2_;
};

}  // namespace

std::unique_ptr<LinearSolver> LinearSolver::blockSchur() {
  return std::make_unique<BlockSchurSolver>();
}

std::unique_ptr<LinearSolver> LinearSolver::make(Kind kind) {
  switch (kind) {
    case Kind::kDense:
      return denseLu();
    case Kind::kKlu:
      return klu();
    case Kind::kBlockSchur:
      return blockSchur();
    case Kind::kAuto:
      break;
  }
  FTB_DEMAND(false, "LinearSolver::make needs a concrete kind");
  return nullptr;
}

LinearSolver::Kind LinearSolver::choose(const Eigen::MatrixXd& pattern, const KktStructure& kkt) {
  // Bodies coupled only through constraints: block elimination wins at every size measured
  // (tests/benchmarks/README.md). Otherwise dense LU for small systems, KLU above.
  std::vector<int> owner(static_cast<size_t>(kkt.n), -1);
  for (size_t b = 0; b < kkt.blocks.size(); ++b)
    for (int k = 0; k < kkt.blocks[b].second; ++k)
      owner[static_cast<size_t>(kkt.blocks[b].first + k)] = static_cast<int>(b);
  for (int c = 0; c < kkt.n; ++c)
    for (int r = 0; r < kkt.n; ++r)
      if (pattern(r, c) != 0.0 && owner[static_cast<size_t>(r)] != owner[static_cast<size_t>(c)])
        return kkt.n + kkt.m <= 200 ? Kind::kDense : Kind::kKlu;
  return Kind::kBlockSchur;
}

}  // namespace ftb::mbs
