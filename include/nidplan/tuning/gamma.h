#pragma once
// The scalar objective gamma = Psi_{beta -> gamma} (thesis 4.3.2): for grasping
// f1(s) (f2(d) + f3(c) + f4(m) + f5(l) + f6(i) + f7(g)) (eq. 4.23), for placing and homing the
// same without f7 (eq. 4.24), with f1..f7 of eqs. 4.25-4.31 and the published constants.

#include <cstddef>

#include "nidplan/tuning/measures.h"

namespace nidplan::tuning {

struct GammaConstants {
  double n_d = 5, n_c = 3, n_m = 2, n_l = 1.1, n_i = 1.1, n_g = 2;
  double g_m = 1000, eps_s = 10, eps_offset = 0.2, eta_l = 50, eta_i = 50, eta_g = 200;
};

/// Minimised by the tuner. `b` is the mean over the scenarios (s the success rate).
double gamma(const Measures& b, const Thresholds& t, bool grasp, const GammaConstants& k = {});

/// A lower bound on gamma of the mean over `scenarios` runs when only `done` of them are
/// known, `partial` their sum: the others may all succeed (s = 1) with d = c = m = l = i = 0,
/// and f7 counts as 0 (a grasp test may run longer than g_m, where f7 grows again). gamma is
/// monotone in each measure, so that of the whole mean is at least this, up to rounding.
double gammaLowerBound(const Measures& partial, std::size_t done, std::size_t scenarios,
                       const Thresholds& t, const GammaConstants& k = {});

}  // namespace nidplan::tuning
