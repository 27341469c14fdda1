// One linear solve of a whole trajectory (T = 100 steps, 14 joints, the grasp's diagonal step
// metric): the block-tridiagonal Cholesky of AICO's Gauss-Newton form, CHOLMOD on the same
// sparse system, and AICO's forward and backward messages, side by side. The three give the
// same trajectory (tests/motion/gauss_newton_test.cpp).
//
//   build/bench/trajectory_solver [--benchmark_min_time=0.5]

#include <benchmark/benchmark.h>

#include "benchmark_main.h"
#include "nidplan/motion/aico_messages.h"
#include "nidplan/motion/aico_sparse.h"
#include "nidplan/motion/block_tridiagonal.h"
#include "nidplan/util/random.h"

using namespace nidplan;

namespace {

// A linearised chain with random positive semi-definite task messages of rank 6 per step.
motion::LinearisedChain randomChain(int T, int n) {
  util::Rng rng(3);
  motion::LinearisedChain chain;
  chain.start = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i)
    w[i] = i < 7 ? 10.0 * (i < 2 ? 0.1 : i < 5 ? 0.2 : 1.0) : 1.0;
  chain.step_metric = w.asDiagonal();
  chain.R.assign(T + 1, Eigen::MatrixXd::Zero(n, n));
  chain.r.assign(T + 1, Eigen::VectorXd::Zero(n));
  for (int t = 1; t <= T; ++t) {
    Eigen::MatrixXd J(6, n);
    for (int i = 0; i < J.size(); ++i)
      J.data()[i] = rng.uniform(-1, 1);
    chain.R[t] = J.transpose() * J;
    for (int i = 0; i < n; ++i)
      chain.r[t][i] = rng.uniform(-1, 1);
  }
  chain.terminal_precision = Eigen::MatrixXd::Identity(n, n);
  chain.terminal_mean = Eigen::VectorXd::Zero(n);
  return chain;
}

void BlockTridiagonal(benchmark::State& state) {
  const motion::LinearisedChain chain = randomChain(100, 14);
  const Eigen::MatrixXd& W = chain.step_metric;
  motion::BlockTridiagonalSolver solver(W, 100);
  Eigen::MatrixXd x(101, 14);
  x.row(0).setZero();
  for (auto _ : state) {
    for (int t = 1; t <= 100; ++t) {
      solver.diagonal(t - 1) = chain.R[t] + W + (t < 100 ? W : chain.terminal_precision);
      solver.rhs(t - 1) = chain.r[t];
    }
    benchmark::DoNotOptimize(solver.solve(x, 1));
  }
}
BENCHMARK(BlockTridiagonal)->Unit(benchmark::kMicrosecond);

void Cholmod(benchmark::State& state) {
  const motion::LinearisedChain chain = randomChain(100, 14);
  for (auto _ : state)
    benchmark::DoNotOptimize(motion::solveSparse(chain));
}
BENCHMARK(Cholmod)->Unit(benchmark::kMicrosecond);

void Messages(benchmark::State& state) {
  const motion::LinearisedChain chain = randomChain(100, 14);
  for (auto _ : state)
    benchmark::DoNotOptimize(motion::solveByMessages(chain));
}
BENCHMARK(Messages)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  return nidplan::bench::runBenchmarks(argc, argv);
}
