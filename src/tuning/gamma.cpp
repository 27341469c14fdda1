#include "nidplan/tuning/gamma.h"

#include <cmath>

namespace nidplan::tuning {

double gamma(const Measures& b, const Thresholds& t, bool grasp, const GammaConstants& k) {
  const double f1 = k.eps_s * (1.0 - b.s + k.eps_offset);  // eq. 4.25
  const double f2 = std::pow(b.d / t.d, k.n_d);            // eq. 4.26
  const double f3 = std::pow(b.c / t.c, k.n_c);            // eq. 4.27
  const double f4 = std::pow(b.m / t.m, k.n_m);            // eq. 4.28
  const double f5 = std::pow(b.l / k.eta_l, k.n_l);        // eq. 4.29
  const double f6 = std::pow(b.i / k.eta_i, k.n_i);        // eq. 4.30
  double sum = f2 + f3 + f4 + f5 + f6;
  if (grasp)
    sum += std::pow((b.g - k.g_m) / (k.eta_g - k.g_m), k.n_g);  // eq. 4.31
  return f1 * sum;                                              // eqs. 4.23, 4.24
}

double gammaLowerBound(const Measures& partial, std::size_t done, std::size_t scenarios,
                       const Thresholds& t, const GammaConstants& k) {
  Measures b = meanOf(partial, scenarios);
  b.s = (partial.s + static_cast<double>(scenarios - done)) / static_cast<double>(scenarios);
  return gamma(b, t, false, k);
}

}  // namespace nidplan::tuning
