#include "nidplan/planning/simulator.h"

#include <algorithm>

namespace nidplan::planning {

namespace {

// The part's outcome for a uniform number u in [0, 1), by its probabilities.
int drawOutcome(const std::vector<relational::Outcome>& outcomes, double u) {
  double total = 0.0;
  for (const relational::Outcome& o : outcomes)
    total += o.probability;
  u *= total;
  double sum = 0.0;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    sum += outcomes[k].probability;
    if (u < sum)
      return static_cast<int>(k);
  }
  return static_cast<int>(outcomes.size()) - 1;
}

int mostLikely(const std::vector<relational::Outcome>& outcomes) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < outcomes.size(); ++k)
    if (outcomes[k].probability > outcomes[best].probability)
      best = k;
  return static_cast<int>(best);
}

}  // namespace

Transition RuleSimulator::apply(const State& s, const relational::Covering& c, int outcome,
                                PartDraw draw) const {
  const relational::Rule& rule = task_->domain().rules.rules[c.rule];
  std::vector<int> parts(rule.parts.size(), -1);
  if (outcome >= 0)
    for (std::size_t i = 0; i < rule.parts.size(); ++i) {
      const relational::ConditionalPart& p = rule.parts[i];
      if (p.outcomes.empty() || !relational::partFires(p, s, c.sub))
        continue;
      if (draw.most_likely) {
        parts[i] = mostLikely(p.outcomes);
      } else {
        const std::uint64_t h = util::Rng::derive(draw.seed, i);
        parts[i] = drawOutcome(p.outcomes, static_cast<double>(h >> 11) * 0x1.0p-53);
      }
    }
  return applyWithParts(s, c, outcome, parts);
}

Transition RuleSimulator::applyWithParts(const State& s, const relational::Covering& c, int outcome,
                                         const std::vector<int>& part_outcomes) const {
  const relational::Rule& rule = task_->domain().rules.rules[c.rule];
  Transition t;
  t.covering = c;
  t.outcome = outcome;
  if (outcome < 0) {
    t.noise = true;
    t.next = s;  // the noise outcome changes nothing we can predict (libPRADA likewise)
    t.probability = rule.noise_probability / rule.probabilityTotal();
    t.parts.assign(rule.parts.size(), -1);
    return t;
  }
  const relational::Outcome& o = rule.outcomes[outcome];
  t.probability = o.probability / rule.probabilityTotal();
  t.reward = o.reward.value_or(0.0);
  t.parts = part_outcomes;
  std::vector<const relational::Outcome*> drawn;
  for (std::size_t i = 0; i < part_outcomes.size(); ++i) {
    if (part_outcomes[i] < 0)
      continue;
    const relational::ConditionalPart& p = rule.parts[i];
    const relational::Outcome& po = p.outcomes[part_outcomes[i]];
    double total = 0.0;
    for (const relational::Outcome& x : p.outcomes)
      total += x.probability;
    t.probability *= po.probability / total;
    t.reward += po.reward.value_or(0.0);
    drawn.push_back(&po);
  }
  t.next = relational::applyOutcomes(s, o, drawn, c.sub, task_->domain().symbols);
  return t;
}

Transition RuleSimulator::sample(const State& s, const GroundAction& a, util::Rng& rng) const {
  const relational::Covering c = task_->coverage().cover(s, a);
  const relational::Rule& rule = task_->domain().rules.rules[c.rule];
  std::vector<double> w;
  w.reserve(rule.outcomes.size() + 1);
  for (const auto& o : rule.outcomes)
    w.push_back(o.probability);
  w.push_back(rule.noise_probability);
  const std::size_t k = rng.categorical(w);
  const int outcome = k == rule.outcomes.size() ? -1 : static_cast<int>(k);
  if (rule.parts.empty())
    return apply(s, c, outcome);
  return apply(s, c, outcome, PartDraw::seeded(rng.next()));
}

std::vector<Transition> RuleSimulator::branches(const State& s, const GroundAction& a) const {
  const relational::Covering c = task_->coverage().cover(s, a);
  const relational::Rule& rule = task_->domain().rules.rules[c.rule];
  // the firing parts, whose outcomes are enumerated like the digits of a number
  std::vector<std::size_t> firing;
  for (std::size_t i = 0; i < rule.parts.size(); ++i)
    if (!rule.parts[i].outcomes.empty() && relational::partFires(rule.parts[i], s, c.sub))
      firing.push_back(i);
  std::vector<Transition> out;
  for (std::size_t k = 0; k < rule.outcomes.size(); ++k) {
    if (rule.outcomes[k].probability <= 0.0)
      continue;
    std::vector<int> parts(rule.parts.size(), -1);
    for (std::size_t i : firing)
      parts[i] = 0;
    for (bool more = true; more;) {
      bool possible = true;
      for (std::size_t i : firing)
        possible = possible && rule.parts[i].outcomes[parts[i]].probability > 0.0;
      if (possible)
        out.push_back(applyWithParts(s, c, static_cast<int>(k), parts));
      more = false;
      for (std::size_t i : firing) {
        if (++parts[i] < static_cast<int>(rule.parts[i].outcomes.size())) {
          more = true;
          break;
        }
        parts[i] = 0;
      }
    }
  }
  if (rule.noise_probability > 0.0)
    out.push_back(apply(s, c, -1));
  return out;
}

}  // namespace nidplan::planning
