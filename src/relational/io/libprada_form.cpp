#include "nidplan/relational/io/libprada_form.h"

#include <algorithm>
#include <vector>

namespace nidplan::relational::io {

namespace {

bool negated(const Literal& l) {
  return l.isBinary() && !l.positive();
}

void renumber(Literal& l, const std::vector<int>& new_index) {
  for (int i = 0; i < l.arity; ++i)
    if (l.args[i].variable)
      l.args[i] = Term::var(new_index[l.args[i].index]);
}

}  // namespace

PradaRule toPradaForm(const Rule& rule) {
  PradaRule out{rule, true};
  Rule& r = out.rule;
  // stable: the positive literals keep their order, and so do the negated ones
  std::stable_partition(r.context.begin(), r.context.end(),
                        [](const Literal& l) { return !negated(l); });
  if (r.is_default)
    return out;

  std::vector<int> order;  // old variable numbers in order of first appearance
  collectVariables(r.action, order);
  for (const Literal& l : r.context)
    collectVariables(l, order);
  for (const Outcome& o : r.outcomes)
    for (const Literal& l : o.changes)
      collectVariables(l, order);
  if (order.size() > static_cast<std::size_t>(kPradaVariables)) {
    out.fits = false;
    return out;
  }
  int largest = 0;
  for (int v : order)
    largest = std::max(largest, v);
  std::vector<int> new_index(static_cast<std::size_t>(largest) + 1, -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  renumber(r.action, new_index);
  for (Literal& l : r.context)
    renumber(l, new_index);
  for (Outcome& o : r.outcomes)
    for (Literal& l : o.changes)
      renumber(l, new_index);
  r.variable_names = standardVariableNames();
  return out;
}

}  // namespace nidplan::relational::io
