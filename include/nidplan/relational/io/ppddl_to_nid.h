#pragma once
// Grounding a PPDDL problem and converting it exactly into NID rules: every reachable ground
// action becomes ground rules with disjoint contexts (the precondition and the conditions of its
// conditional effects, split by Shannon expansion), whose outcomes are the flattened
// probabilistic branches (nested probabilities multiplied out, identical branches merged, the
// missing mass an explicit no-change). An action with many conditions keeps its conditional
// effects factored: conditional parts of its rules, drawn independently (ConversionLimits). The
// rules define the same transition distribution as the PPDDL semantics; rewards ride on the
// outcomes and the goal reward on the goal.

#include <string>
#include <vector>

#include "nidplan/relational/domain.h"
#include "nidplan/relational/io/ppddl.h"

namespace nidplan::relational::io {

struct ConvertedProblem {
  Domain domain;
  std::string name;                       // the problem's name inside its file
  std::vector<std::string> symbol_names;  // PPDDL name of each symbol (by SymbolId)
  std::vector<std::string> object_names;  // PPDDL name of each object (by ObjectIndex)
  std::size_t ground_actions = 0;         // reachable ground actions
  std::size_t static_facts = 0;           // facts of predicates no action changes (compiled away)
};

/// How far the conversion goes before it refuses a problem as too large to write as rules.
struct ConversionLimits {
  // Each disjoint context becomes a rule: a formula such as (and (or a b) (or c d) ...) has
  // exponentially many, and past this many one action's rules would not fit in memory anyway.
  std::size_t max_contexts = 10000;
  // Branches that end false make no context but cost time: the case splits of one ground
  // action (and of the goal) are bounded too.
  std::size_t max_splits = 1000000;
  // Grounding keeps only the ground actions relaxed-reachable from the start state; past this
  // many the problem is refused at the problem, before their rules fill the memory
  // (bench/limits' road map reaches 0.94 GB at the bound).
  std::size_t max_ground_actions = 1000000;
  // Bindings of the parameters that grounding tries (each joined from reached atoms, or, for
  // parameters no positive precondition atom names, every object of the type).
  std::size_t max_bindings = 20000000;
  // A ground action whose conditional effects name more distinct conditions than this keeps
  // them factored, as conditional parts of its rules (relational::ConditionalPart), instead of
  // one rule per truth assignment (2^k of them). libPRADA's files cannot hold such rules.
  std::size_t factor_above = 12;
};

/// Throws util::InputError (with the PPDDL file's location) for goals that are not a
/// conjunction of literals, for predicates and actions of more than kMaxArity parameters or
/// with more objects than their arity can name (relational::maxObjectsForArity), for problems
/// beyond `limits`, and for effects with too many conditions to split (more than 16 distinct
/// conditions in one conjunct of a factored effect).
ConvertedProblem convertToNid(const ppddl::Domain& domain, const ppddl::Problem& problem,
                              const ConversionLimits& limits = {});

/// A PPDDL name as a libPRADA name: '-' and other characters become '_'.
std::string nidName(const std::string& ppddl_name);

}  // namespace nidplan::relational::io
