#pragma once
// Between the IPPC server's messages and the converted relational problem: a <state> (atoms
// with PPDDL predicate and object names, the <fluent> reward; static facts are never sent)
// becomes a relational::State, and a ground action becomes the compact <act> message. PPDDL
// names are case-insensitive, so names are compared lower-cased.

#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "nidplan/ippc/xml.h"
#include "nidplan/relational/coverage.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"

namespace nidplan::ippc {

struct ServerState {
  relational::State state;  // derived symbols computed
  double reward = 0.0;      // the reward fluent; 0 when the server sends none
  bool has_reward = false;
  bool is_goal = false;  // <is-goal/>
};

/// "3", "-2", "5/2", "0.25" (mdpsim prints rationals as n or n/d); InputError otherwise.
double parseNumber(const std::string& text, const std::string& what);

class StateMapping {
 public:
  /// `problem` must outlive the mapping. `ignored_predicates`: PPDDL predicates that may appear
  /// in a state but are not symbols of the converted domain (its static predicates, which the
  /// conversion compiled away); their atoms are skipped.
  explicit StateMapping(const relational::io::ConvertedProblem& problem,
                        const std::vector<std::string>& ignored_predicates = {});

  /// The server's <state> as a state of the converted domain. InputError for an unknown
  /// predicate, function or object, a wrong number of terms, or an element that is not a state.
  ServerState toState(const xml::Element& state) const;
  /// A state as the server sends it: its atoms, then the reward fluent when `reward` is set.
  xml::Element toXml(const relational::State& state, std::optional<double> reward = std::nullopt,
                     bool is_goal = false) const;

  /// <act><action><name>move-car</name><term>l-1-1</term>...</action></act>
  xml::Element actMessage(const relational::GroundAction& a) const;
  /// "(move-car l-1-1 l-1-2)", the form the server's error messages quote.
  std::string actionText(const relational::GroundAction& a) const;
  /// The ground action an <act> names, or nullopt if its action or an object is unknown.
  std::optional<relational::GroundAction> toAction(const xml::Element& act) const;

  const relational::io::ConvertedProblem& problem() const { return *problem_; }

 private:
  std::optional<relational::ObjectIndex> object(const std::string& name) const;

  const relational::io::ConvertedProblem* problem_;
  std::unordered_map<std::string, relational::SymbolId> predicates_;  // lower-cased PPDDL name
  std::unordered_map<std::string, relational::SymbolId> actions_;
  std::unordered_map<std::string, relational::ObjectIndex> objects_;
  std::unordered_set<std::string> ignored_;
};

/// The predicates of `domain` that are not symbols of `problem` (the static ones), for
/// StateMapping's `ignored_predicates`.
std::vector<std::string> staticPredicates(const relational::io::ppddl::Domain& domain,
                                          const relational::io::ConvertedProblem& problem);

}  // namespace nidplan::ippc
