#include "nidplan/tuning/elitist_cma_es.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nidplan::tuning {

Eigen::VectorXd Box::project(const Eigen::VectorXd& x) const {
  return x.cwiseMax(lower).cwiseMin(upper);
}

double Box::penaltyOf(const Eigen::VectorXd& x) const {
  return penalty * (x - project(x)).squaredNorm();
}

ElitistCmaEs::Constants ElitistCmaEs::Constants::forProblem(int n, int lambda) {
  Constants k;
  const double dn = n, dl = lambda;
  k.d = 1.0 + dn / (2.0 * dl);  // not integer division (a pitfall of older implementations)
  k.p_target = 1.0 / (5.0 + std::sqrt(dl) / 2.0);
  k.c_p = k.p_target * dl / (2.0 + k.p_target * dl);
  k.c_c = 2.0 / (dn + 2.0);
  k.c_cov = 2.0 / (dn * dn + 6.0);
  k.p_thresh = 0.44;
  return k;
}

ElitistCmaEs::ElitistCmaEs(const Eigen::VectorXd& x0, double f0, double sigma0, int lambda,
                           std::uint64_t seed)
    : n_(static_cast<int>(x0.size())),
      lambda_(lambda),
      k_(Constants::forProblem(static_cast<int>(x0.size()), lambda)),
      x_(x0),
      p_c_(Eigen::VectorXd::Zero(x0.size())),
      f_(f0),
      sigma_(sigma0),
      p_s_(k_.p_target),
      C_(Eigen::MatrixXd::Identity(x0.size(), x0.size())),
      A_(Eigen::MatrixXd::Identity(x0.size(), x0.size())),
      engine_(seed) {
  if (n_ < 1 || lambda_ < 1 || !(sigma0 > 0.0))
    throw std::invalid_argument("ElitistCmaEs: bad dimension, lambda or sigma");
}

const std::vector<Eigen::VectorXd>& ElitistCmaEs::ask() {
  // standard normal z by Box-Muller on the engine's raw bits (portable, unlike
  // std::normal_distribution)
  auto uniform = [&]() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; };
  candidates_.assign(static_cast<std::size_t>(lambda_), Eigen::VectorXd(n_));
  for (auto& c : candidates_) {
    Eigen::VectorXd z(n_);
    for (int i = 0; i < n_; i += 2) {
      const double r = std::sqrt(-2.0 * std::log(uniform())), t = 2.0 * M_PI * uniform();
      z[i] = r * std::cos(t);
      if (i + 1 < n_)
        z[i + 1] = r * std::sin(t);
    }
    c = x_ + sigma_ * (A_ * z);
  }
  asked_ = true;
  return candidates_;
}

void ElitistCmaEs::tell(const std::vector<double>& fitness) {
  if (!asked_ || fitness.size() != candidates_.size())
    throw std::logic_error("ElitistCmaEs::tell needs one fitness per candidate of the last ask()");
  asked_ = false;
  ++generation_;
  std::size_t best = 0, successes = 0;
  for (std::size_t k = 0; k < fitness.size(); ++k) {
    if (fitness[k] <= f_)
      ++successes;
    if (fitness[k] < fitness[best])
      best = k;
  }
  // success rule: the smoothed rate of offspring at least as good as the parent
  const double sigma_old = sigma_;
  p_s_ = (1.0 - k_.c_p) * p_s_ +
         k_.c_p * static_cast<double>(successes) / static_cast<double>(lambda_);
  sigma_ *= std::exp((p_s_ - k_.p_target) / (k_.d * (1.0 - k_.p_target)));
  if (fitness[best] > f_)
    return;
  const Eigen::VectorXd step = (candidates_[best] - x_) / sigma_old;
  x_ = candidates_[best];
  f_ = fitness[best];
  if (p_s_ < k_.p_thresh) {
    p_c_ = (1.0 - k_.c_c) * p_c_ + std::sqrt(k_.c_c * (2.0 - k_.c_c)) * step;
    C_ = (1.0 - k_.c_cov) * C_ + k_.c_cov * p_c_ * p_c_.transpose();
  } else {
    // the step was long enough: do not lengthen the path, keep C from shrinking along it
    p_c_ = (1.0 - k_.c_c) * p_c_;
    C_ =
        (1.0 - k_.c_cov) * C_ + k_.c_cov * (p_c_ * p_c_.transpose() + k_.c_c * (2.0 - k_.c_c) * C_);
  }
  C_ = 0.5 * (C_ + C_.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(C_);
  if (llt.info() == Eigen::Success)
    A_ = llt.matrixL();
}

std::string ElitistCmaEs::save() const {
  std::ostringstream out;
  out.precision(17);
  out << "elitist-cma-es 1\n" << n_ << " " << lambda_ << " " << generation_ << "\n";
  out << f_ << " " << sigma_ << " " << p_s_ << "\n";
  for (int i = 0; i < n_; ++i)
    out << x_[i] << (i + 1 < n_ ? " " : "\n");
  for (int i = 0; i < n_; ++i)
    out << p_c_[i] << (i + 1 < n_ ? " " : "\n");
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j)
      out << C_(i, j) << (j + 1 < n_ ? " " : "\n");
  out << engine_ << "\n";
  return out.str();
}

ElitistCmaEs ElitistCmaEs::restore(const std::string& text, int dimension, int lambda) {
  std::istringstream in(text);
  std::string tag;
  int version = 0;
  in >> tag >> version;
  if (tag != "elitist-cma-es" || version != 1)
    throw std::runtime_error("not an elitist CMA-ES state");
  ElitistCmaEs e;
  in >> e.n_ >> e.lambda_;
  if (!in)
    throw std::runtime_error("damaged elitist CMA-ES state");
  // before anything sized by the file: a damaged n would allocate an n x n matrix
  if (e.n_ != dimension || e.lambda_ != lambda)
    throw std::runtime_error("the CMA-ES state is not of " + std::to_string(dimension) +
                             " precisions and lambda " + std::to_string(lambda) + " (it says " +
                             std::to_string(e.n_) + " and " + std::to_string(e.lambda_) + ")");
  in >> e.generation_ >> e.f_ >> e.sigma_ >> e.p_s_;
  if (!in || e.n_ < 1 || e.lambda_ < 1)
    throw std::runtime_error("damaged elitist CMA-ES state");
  e.k_ = Constants::forProblem(e.n_, e.lambda_);
  e.x_.resize(e.n_);
  e.p_c_.resize(e.n_);
  e.C_.resize(e.n_, e.n_);
  for (int i = 0; i < e.n_; ++i)
    in >> e.x_[i];
  for (int i = 0; i < e.n_; ++i)
    in >> e.p_c_[i];
  for (int i = 0; i < e.n_; ++i)
    for (int j = 0; j < e.n_; ++j)
      in >> e.C_(i, j);
  in >> e.engine_;
  if (!in)
    throw std::runtime_error("damaged elitist CMA-ES state");
  // a state that reads but could not have been saved: sigma and the rate would poison every
  // candidate after it
  if (!(e.sigma_ > 0.0) || !std::isfinite(e.sigma_))
    throw std::runtime_error("damaged elitist CMA-ES state (sigma " + std::to_string(e.sigma_) +
                             " is not positive and finite)");
  if (!(e.p_s_ >= 0.0 && e.p_s_ <= 1.0))
    throw std::runtime_error("damaged elitist CMA-ES state (success rate outside [0, 1])");
  if (std::isnan(e.f_) || !e.x_.allFinite() || !e.p_c_.allFinite() || !e.C_.allFinite())
    throw std::runtime_error("damaged elitist CMA-ES state (a value is not finite)");
  Eigen::LLT<Eigen::MatrixXd> llt(e.C_);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("damaged elitist CMA-ES state (C)");
  e.A_ = llt.matrixL();
  return e;
}

}  // namespace nidplan::tuning
