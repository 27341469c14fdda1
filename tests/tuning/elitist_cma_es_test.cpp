// The elitist CMA-ES against evaluation budgets of a faithful implementation (medians over 51
// seeded runs; docs/tuning.md, "The library"), its constants, exact save/restore, and the box
// handling.

#include "nidplan/tuning/elitist_cma_es.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

using Eigen::VectorXd;
using nidplan::tuning::Box;
using nidplan::tuning::ElitistCmaEs;

namespace {

using Fn = std::function<double(const VectorXd&)>;

double sphere(const VectorXd& x) {
  return x.squaredNorm();
}
double ellipsoid(const VectorXd& x) {
  const auto n = static_cast<double>(x.size());
  double s = 0.0;
  for (int i = 0; i < x.size(); ++i)
    s += std::pow(10.0, 6.0 * i / (n - 1)) * x[i] * x[i];
  return s;
}
double rosenbrock(const VectorXd& x) {
  double s = 0.0;
  for (int i = 0; i + 1 < x.size(); ++i)
    s += 100.0 * std::pow(x[i] * x[i] - x[i + 1], 2) + std::pow(x[i] - 1.0, 2);
  return s;
}

/// Evaluations until f < 1e-10, the initial evaluation counted; 0 if not reached by `limit`.
std::size_t evaluationsToTarget(const Fn& f, const VectorXd& x0, double sigma0, int lambda,
                                std::uint64_t seed, std::size_t limit) {
  ElitistCmaEs es(x0, f(x0), sigma0, lambda, seed);
  std::size_t evals = 1;
  while (evals < limit) {
    const auto& xs = es.ask();
    std::vector<double> fx;
    for (const auto& x : xs)
      fx.push_back(f(x));
    evals += xs.size();
    es.tell(fx);
    if (es.parentFitness() < 1e-10)
      return evals;
  }
  return 0;
}

struct Budget {
  std::size_t median;
  std::size_t succeeded;  // runs within the limit
};

Budget runs(const Fn& f, const VectorXd& x0, double sigma0, int lambda, std::size_t limit,
            int seeds) {
  std::vector<std::size_t> e;
  std::size_t ok = 0;
  for (int s = 1; s <= seeds; ++s) {
    const std::size_t n =
        evaluationsToTarget(f, x0, sigma0, lambda, static_cast<std::uint64_t>(s), limit);
    ok += n > 0 ? 1 : 0;
    e.push_back(n > 0 ? n : limit * 10);
  }
  std::sort(e.begin(), e.end());
  ::testing::Test::RecordProperty("median_evaluations", static_cast<int>(e[e.size() / 2]));
  std::printf("median %zu evaluations, worst %zu, %zu of %d within %zu\n", e[e.size() / 2],
              e.back(), ok, seeds, limit);
  return {e[e.size() / 2], ok};
}

}  // namespace

TEST(ElitistCmaEs, ConstantsOfIgelHansenRoth) {
  const auto k = ElitistCmaEs::Constants::forProblem(10, 40);
  EXPECT_NEAR(k.d, 1.125, 1e-12);
  EXPECT_NEAR(k.p_target, 1.0 / (5.0 + std::sqrt(40.0) / 2.0), 1e-12);
  EXPECT_NEAR(k.p_target, 0.1225, 5e-5);
  EXPECT_NEAR(k.c_p, 0.710, 5e-4);
  EXPECT_NEAR(k.c_c, 2.0 / 12.0, 1e-12);
  EXPECT_NEAR(k.c_cov, 2.0 / 106.0, 1e-12);
  const auto one = ElitistCmaEs::Constants::forProblem(10, 1);  // the (1+1) values
  EXPECT_NEAR(one.d, 6.0, 1e-12);
  EXPECT_NEAR(one.p_target, 2.0 / 11.0, 1e-12);
  EXPECT_NEAR(one.c_p, 1.0 / 12.0, 1e-12);
}

TEST(ElitistCmaEs, Sphere10DWithinThePublishedBudget) {
  const Budget b = runs(sphere, VectorXd::Ones(10), 1.0, 40, 7000, 21);
  EXPECT_EQ(b.succeeded, 21u);
  EXPECT_NEAR(static_cast<double>(b.median), 5041.0, 0.1 * 5041.0);
}

TEST(ElitistCmaEs, Ellipsoid10DWithinThePublishedBudget) {
  const Budget b = runs(ellipsoid, VectorXd::Ones(10), 1.0, 40, 25000, 21);
  EXPECT_GE(b.succeeded, 20u);  // >= 95%
  EXPECT_NEAR(static_cast<double>(b.median), 18721.0, 0.1 * 18721.0);
}

TEST(ElitistCmaEs, Rosenbrock10DWithinThePublishedBudget) {
  const Budget b = runs(rosenbrock, VectorXd::Zero(10), 0.5, 40, 25000, 21);
  EXPECT_GE(b.succeeded, 20u);
  EXPECT_NEAR(static_cast<double>(b.median), 18481.0, 0.1 * 18481.0);
}

TEST(ElitistCmaEs, OnePlusOneSphere10D) {
  const Budget b = runs(sphere, VectorXd::Ones(10), 1.0, 1, 3000, 21);
  EXPECT_EQ(b.succeeded, 21u);
  EXPECT_NEAR(static_cast<double>(b.median), 963.0, 150.0);
}

TEST(ElitistCmaEs, SavedStateContinuesExactly) {
  ElitistCmaEs a(VectorXd::Ones(6), sphere(VectorXd::Ones(6)), 0.7, 8, 42);
  auto step = [](ElitistCmaEs& es) {
    const auto& xs = es.ask();
    std::vector<double> fx;
    for (const auto& x : xs)
      fx.push_back(rosenbrock(x));
    es.tell(fx);
  };
  for (int g = 0; g < 15; ++g)
    step(a);
  ElitistCmaEs b = ElitistCmaEs::restore(a.save(), 6, 8);
  for (int g = 0; g < 15; ++g) {
    step(a);
    step(b);
  }
  EXPECT_EQ(a.parent(), b.parent());
  EXPECT_EQ(a.sigma(), b.sigma());
  EXPECT_EQ(a.covariance(), b.covariance());
  EXPECT_EQ(a.generation(), 30u);
  EXPECT_EQ(a.save(), b.save());
  EXPECT_THROW(ElitistCmaEs::restore("nonsense", 6, 8), std::runtime_error);
  // a state of another size or lambda is refused (tuning_run_test checks that it is before
  // anything the state's own sizes ask for is allocated)
  EXPECT_THROW(ElitistCmaEs::restore(a.save(), 5, 8), std::runtime_error);
  EXPECT_THROW(ElitistCmaEs::restore(a.save(), 6, 9), std::runtime_error);
}

TEST(ElitistCmaEs, BoxPenaltyFindsTheOptimumOnTheBoundary) {
  // the unconstrained optimum (5, 5, 5) lies outside [-1, 1]^3: the best point in the box is the
  // corner
  Box box{VectorXd::Constant(3, -1.0), VectorXd::Constant(3, 1.0), 1.0};
  auto f = [&](const VectorXd& x) {
    return (box.project(x) - VectorXd::Constant(3, 5.0)).squaredNorm() + box.penaltyOf(x);
  };
  ElitistCmaEs es(VectorXd::Zero(3), f(VectorXd::Zero(3)), 0.5, 10, 3);
  for (int g = 0; g < 200; ++g) {
    const auto& xs = es.ask();
    std::vector<double> fx;
    for (const auto& x : xs)
      fx.push_back(f(x));
    es.tell(fx);
  }
  EXPECT_LT((box.project(es.parent()) - VectorXd::Constant(3, 1.0)).norm(), 1e-3);
  // the search distribution itself was never clamped: the parent may sit just outside
  EXPECT_LT(box.penaltyOf(es.parent()), 1e-2);
}
