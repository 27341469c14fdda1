#include "nidplan/tuning/measures.h"

namespace nidplan::tuning {

bool successful(const Measures& b, const Thresholds& t, bool grasp) {
  return b.c < t.c && b.m < t.m && b.d < t.d && b.i < t.i && (!grasp || b.g >= t.g);
}

void add(Measures& sum, const Measures& run) {
  sum.d += run.d;
  sum.c += run.c;
  sum.m += run.m;
  sum.l += run.l;
  sum.i += run.i;
  sum.g += run.g;
  sum.s += run.s;
}

Measures meanOf(const Measures& sum, std::size_t count) {
  Measures out = sum;
  if (count == 0)
    return out;
  const double k = static_cast<double>(count);
  out.d /= k;
  out.c /= k;
  out.m /= k;
  out.l /= k;
  out.i /= k;
  out.g /= k;
  out.s /= k;
  return out;
}

Measures mean(const std::vector<Measures>& v) {
  Measures sum;
  for (const Measures& b : v)
    add(sum, b);
  return meanOf(sum, v.size());
}

}  // namespace nidplan::tuning
