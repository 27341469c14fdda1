#include "nidplan/motion/aico_sparse.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <stdexcept>
#include <vector>

namespace nidplan::motion {

Eigen::MatrixXd solveSparse(const LinearisedChain& chain) {
  const int n = chain.dof(), T = chain.horizon();
  const Eigen::MatrixXd& W = chain.step_metric;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(T) * 3 * n * n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(T * n);
  auto addBlock = [&](int bi, int bj, const Eigen::MatrixXd& m) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (m(i, j) != 0.0)
          entries.emplace_back(bi * n + i, bj * n + j, m(i, j));
  };
  // Unknown block k holds q_{k+1}.
  for (int t = 1; t <= T; ++t) {
    const int k = t - 1;
    Eigen::MatrixXd diag = W + chain.R[t];  // the transition from q_{t-1}
    g.segment(k * n, n) = chain.r[t];
    if (t < T) {
      diag += W;  // the transition to q_{t+1}
      addBlock(k, k + 1, -W);
      addBlock(k + 1, k, -W);
    } else {
      diag += chain.terminal_precision;
      g.segment(k * n, n) += chain.terminal_precision * chain.terminal_mean;
    }
    if (t == 1)
      g.segment(0, n) += W * chain.start;
    addBlock(k, k, diag);
  }
  Eigen::SparseMatrix<double> H(T * n, T * n);
  H.setFromTriplets(entries.begin(), entries.end());

  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod;
  cholmod.compute(H);
  if (cholmod.info() != Eigen::Success)
    throw std::runtime_error("CHOLMOD: the trajectory system is not positive definite");
  const Eigen::VectorXd x = cholmod.solve(g);
  if (cholmod.info() != Eigen::Success)
    throw std::runtime_error("CHOLMOD: solve failed");

  Eigen::MatrixXd b(T + 1, n);
  b.row(0) = chain.start.transpose();
  for (int t = 1; t <= T; ++t)
    b.row(t) = x.segment((t - 1) * n, n).transpose();
  return b;
}

}  // namespace nidplan::motion
