#pragma once
// The elitist (1+lambda)-CMA-ES (Igel, Suttorp & Hansen, GECCO 2006; Igel, Hansen & Roth,
// Evolutionary Computation 15(1), 2007, section 3), the optimiser of the thesis (4.4, with
// lambda = 40). One parent; lambda offspring from N(x, sigma^2 C); the success rule adapts sigma;
// the best offspring replaces the parent when it is not worse, and then updates C through the
// evolution path p_c. Minimises. Ask/tell, so the lambda evaluations of a
// generation can run in parallel, and the whole state can be saved and restored exactly.

#include <Eigen/Dense>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace nidplan::tuning {

/// A box the search stays in without clamping the search distribution: a candidate outside it
/// is evaluated at its projection into the box, plus `penalty` times its squared distance.
struct Box {
  Eigen::VectorXd lower, upper;
  double penalty = 1.0;

  Eigen::VectorXd project(const Eigen::VectorXd& x) const;
  double penaltyOf(const Eigen::VectorXd& x) const;
};

class ElitistCmaEs {
 public:
  struct Constants {
    double d, p_target, c_p, c_c, c_cov, p_thresh;
    /// Igel, Hansen & Roth (2007), section 3, for dimension n and lambda offspring.
    static Constants forProblem(int n, int lambda);
  };

  /// Starts from parent x0 with fitness f0 and step size sigma0; C = I, p_c = 0, p_s = p_target.
  ElitistCmaEs(const Eigen::VectorXd& x0, double f0, double sigma0, int lambda, std::uint64_t seed);

  /// The next generation's lambda candidates (where the objective is to be evaluated).
  const std::vector<Eigen::VectorXd>& ask();
  /// Their fitness values, in the order ask() gave them.
  void tell(const std::vector<double>& fitness);

  /// The parent's fitness measured again (noisy objectives: on the scenes its offspring are about
  /// to be measured on), so that a lucky first measurement does not keep it for ever.
  void rescoreParent(double fitness) { f_ = fitness; }
  const Eigen::VectorXd& parent() const { return x_; }
  double parentFitness() const { return f_; }
  double sigma() const { return sigma_; }
  double successRate() const { return p_s_; }
  const Eigen::MatrixXd& covariance() const { return C_; }
  int lambda() const { return lambda_; }
  int dimension() const { return n_; }
  const Constants& constants() const { return k_; }
  std::size_t generation() const { return generation_; }

  /// The complete state (parent, sigma, paths, C, generation, random engine) as text, and back:
  /// a restored optimiser continues exactly as the saved one would have. restore() refuses
  /// (std::runtime_error) a state not of `dimension` and `lambda` before allocating anything
  /// sized by the text, so that a damaged size cannot exhaust memory.
  std::string save() const;
  static ElitistCmaEs restore(const std::string& text, int dimension, int lambda);

 private:
  ElitistCmaEs() = default;

  int n_ = 0, lambda_ = 1;
  Constants k_{};
  Eigen::VectorXd x_, p_c_;
  double f_ = 0.0, sigma_ = 1.0, p_s_ = 0.0;
  Eigen::MatrixXd C_, A_;  // A: Cholesky factor of C
  std::vector<Eigen::VectorXd> candidates_;
  bool asked_ = false;
  std::size_t generation_ = 0;
  std::mt19937_64 engine_;
};

}  // namespace nidplan::tuning
