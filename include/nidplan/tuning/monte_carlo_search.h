#pragma once
// The thesis's Monte Carlo baseline (chapter V): candidates drawn uniformly in the box, the best
// kept. Same ask/tell and save/restore as the CMA-ES, so the tuner drives both alike.

#include <Eigen/Dense>
#include <random>
#include <string>
#include <vector>

namespace nidplan::tuning {

class MonteCarloSearch {
 public:
  MonteCarloSearch(Eigen::VectorXd lower, Eigen::VectorXd upper, int batch, std::uint64_t seed);

  const std::vector<Eigen::VectorXd>& ask();
  void tell(const std::vector<double>& fitness);

  /// The best's fitness measured again (noisy objectives), what the next candidates must beat.
  void rescoreBest(double fitness) { best_f_ = fitness; }
  const Eigen::VectorXd& best() const { return best_; }
  double bestFitness() const { return best_f_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  int batch() const { return batch_; }

  std::string save() const;
  /// The saved state; std::runtime_error if it is damaged or not of this box and batch, the
  /// sizes compared before anything sized by the text is allocated.
  static MonteCarloSearch restore(const std::string& text, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper, int batch);
  bool hasBest() const { return has_best_; }

 private:
  MonteCarloSearch() = default;
  Eigen::VectorXd lower_, upper_, best_;
  double best_f_ = 0.0;
  bool has_best_ = false;
  int batch_ = 1;
  std::vector<Eigen::VectorXd> candidates_;
  std::mt19937_64 engine_;
};

}  // namespace nidplan::tuning
