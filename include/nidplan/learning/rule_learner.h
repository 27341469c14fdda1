#pragma once
// Learning NID rules from experience (Pasula, Zettlemoyer & Kaelbling, JAIR 29, 2007), as
// libPRADA's learner does it (docs/loop.md, "nidplan learn"): a greedy search
// over rule sets from the default rule alone, by search operators picked at random by weight,
// accepting the best proposal when it raises the score
//   sum_i log L_i - alpha * sum over rules (#context literals + #outcome literals),
// with each rule's outcomes fit to the experiences it covers (their changes abstracted into the
// rule's variables, distinct ones merged, probabilities their frequencies, the p_min = 0
// fit, not libPRADA's penalised optimisation; outcomes whose removal to noise raises the score
// removed greedily) and the default rule's noise refit. An outcome explains an experience when
// applying it to the state gives the next state.
// Binary symbols only: a change of a function value counts as noise.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nidplan/relational/io/experience_file.h"
#include "nidplan/relational/rule.h"

namespace nidplan::learning {

struct LearnerSettings {
  double alpha = 0.5;            // complexity penalty per literal (libPRADA's demo value)
  double p_min = 1e-10;          // noise outcome's likelihood factor in a rule
  double p_min_default = 1e-11;  // and in the default rule
  double min_default_noise = 0.05;
  int max_changed_objects = 5;  // ExplainExamples: changed objects that become variables
  int max_steps = 1000;         // search steps (each one operator call)
  std::uint64_t seed = 1;
};

/// The search operators, with libPRADA's weights (those for function symbols left out).
enum class SearchOperator {
  ExplainExamples,
  DropContextLiterals,
  DropReferences,
  DropRules,
  SplitOnLiterals,
  AddLiterals,
  AddReferences,
};
const char* toString(SearchOperator op);

struct LearnedRules {
  relational::RuleSet rules;  // the default rule first, then the learned ones
  double score = 0.0;
  int steps = 0;                         // operator calls
  std::size_t scored = 0;                // candidate rule sets scored in all steps
  std::vector<SearchOperator> accepted;  // the operator of each accepted step, in order
};

/// The score of a rule set (non-default rules; their outcomes are refit to what they cover,
/// rules that cover nothing are dropped, the default rule is added and fit). `fitted`, if
/// given, receives the rules as scored.
double scoreRules(const std::vector<relational::Rule>& rules,
                  const std::vector<relational::io::Experience>& experiences,
                  const relational::SymbolTable& symbols, const LearnerSettings& settings,
                  relational::RuleSet* fitted = nullptr);

/// The search. `on_step` (if given) after each accepted step. Deterministic for a seed.
/// util::InputError for bad settings or no experiences.
LearnedRules learnRules(const std::vector<relational::io::Experience>& experiences,
                        const relational::SymbolTable& symbols, const LearnerSettings& settings,
                        const std::function<void(const LearnedRules&)>& on_step = {});

}  // namespace nidplan::learning
