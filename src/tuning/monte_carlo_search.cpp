#include "nidplan/tuning/monte_carlo_search.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nidplan::tuning {

MonteCarloSearch::MonteCarloSearch(Eigen::VectorXd lower, Eigen::VectorXd upper, int batch,
                                   std::uint64_t seed)
    : lower_(std::move(lower)), upper_(std::move(upper)), batch_(batch), engine_(seed) {
  if (lower_.size() != upper_.size() || batch_ < 1)
    throw std::invalid_argument("MonteCarloSearch: bad box or batch");
}

const std::vector<Eigen::VectorXd>& MonteCarloSearch::ask() {
  candidates_.assign(static_cast<std::size_t>(batch_), Eigen::VectorXd(lower_.size()));
  for (auto& c : candidates_)
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
      c[i] = lower_[i] + u * (upper_[i] - lower_[i]);
    }
  return candidates_;
}

void MonteCarloSearch::tell(const std::vector<double>& fitness) {
  if (fitness.size() != candidates_.size())
    throw std::logic_error("MonteCarloSearch::tell: one fitness per candidate");
  for (std::size_t k = 0; k < fitness.size(); ++k)
    if (!has_best_ || fitness[k] < best_f_) {
      best_ = candidates_[k];
      best_f_ = fitness[k];
      has_best_ = true;
    }
}

std::string MonteCarloSearch::save() const {
  std::ostringstream out;
  out.precision(17);
  const auto n = lower_.size();
  out << "monte-carlo 1\n" << n << " " << batch_ << " " << has_best_ << " " << best_f_ << "\n";
  for (Eigen::Index i = 0; i < n; ++i)
    out << lower_[i] << " " << upper_[i] << " " << (has_best_ ? best_[i] : 0.0) << "\n";
  out << engine_ << "\n";
  return out.str();
}

MonteCarloSearch MonteCarloSearch::restore(const std::string& text, const Eigen::VectorXd& lower,
                                           const Eigen::VectorXd& upper, int batch) {
  std::istringstream in(text);
  std::string tag;
  int version = 0;
  Eigen::Index n = 0;
  MonteCarloSearch m;
  in >> tag >> version >> n >> m.batch_;
  if (tag != "monte-carlo" || version != 1 || !in)
    throw std::runtime_error("not a Monte Carlo search state");
  // before anything sized by the file: a damaged n would allocate n rows
  if (n != lower.size() || m.batch_ != batch)
    throw std::runtime_error("the Monte Carlo state is not of this run's box and batch (" +
                             std::to_string(lower.size()) + " precisions, batch " +
                             std::to_string(batch) + "; it says " + std::to_string(n) + " and " +
                             std::to_string(m.batch_) + ")");
  in >> m.has_best_ >> m.best_f_;
  m.lower_.resize(n);
  m.upper_.resize(n);
  m.best_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    in >> m.lower_[i] >> m.upper_[i] >> m.best_[i];
  in >> m.engine_;
  if (!in || m.batch_ < 1 || !m.lower_.allFinite() || !m.upper_.allFinite() ||
      (m.lower_.array() > m.upper_.array()).any() ||
      (m.has_best_ && (std::isnan(m.best_f_) || !m.best_.allFinite())))
    throw std::runtime_error("damaged Monte Carlo search state");
  if (m.lower_ != lower || m.upper_ != upper)
    throw std::runtime_error("the Monte Carlo state is not of this run's box and batch");
  return m;
}

}  // namespace nidplan::tuning
