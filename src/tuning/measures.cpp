#include "nidplan/tuning/measures.h"

namespace nidplan::tuning {

bool successful(const Measures& b, const Thresholds& t, bool grasp) {
  return b.c < t.c && b.m < t.m && b.d < t.d && b.i < t.i && (!grasp || b.g >= t.g);
}

Measures mean(const std::vector<Measures>& v) {
  Measures out;
  if (v.empty())
    return out;
  for (const Measures& b : v) {
    out.d += b.d;
    out.c += b.c;
    out.m += b.m;
    out.l += b.l;
    out.i += b.i;
    out.g += b.g;
    out.s += b.s;
  }
  const double k = static_cast<double>(v.size());
  out.d /= k;
  out.c /= k;
  out.m /= k;
  out.l /= k;
  out.i /= k;
  out.g /= k;
  out.s /= k;
  return out;
}

}  // namespace nidplan::tuning
