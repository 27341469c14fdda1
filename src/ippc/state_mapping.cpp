#include "nidplan/ippc/state_mapping.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace nidplan::ippc {

using relational::GroundAction;
using relational::ObjectIndex;
using relational::State;
using relational::SymbolId;

namespace {

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string formatNumber(double v) {
  // integers as integers (what mdpsim prints), others with enough digits to read back exactly
  if (std::abs(v) < 1e15 && v == std::floor(v))
    return std::to_string(static_cast<long long>(v));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string atomText(const xml::Element& atom) {
  std::string s = "(" + (atom.has("predicate") ? atom.childText("predicate") : std::string("?"));
  for (const xml::Element& t : atom.children)
    if (t.name == "term")
      s += " " + t.trimmedText();
  return s + ")";
}

}  // namespace

double parseNumber(const std::string& text, const std::string& what) {
  auto fail = [&]() -> double {
    throw util::InputError(what + ": \"" + text + "\" is not a number");
  };
  const std::size_t slash = text.find('/');
  auto one = [&](const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
      return fail();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
      return fail();
    return v;
  };
  if (slash == std::string::npos)
    return one(text);
  const double n = one(text.substr(0, slash));
  const double d = one(text.substr(slash + 1));
  if (d == 0.0)
    return fail();
  return n / d;
}

StateMapping::StateMapping(const relational::io::ConvertedProblem& problem,
                           const std::vector<std::string>& ignored_predicates)
    : problem_(&problem) {
  const auto& symbols = problem.domain.symbols;
  if (problem.symbol_names.size() != symbols.size() ||
      problem.object_names.size() != problem.domain.objects.size())
    throw util::InputError("the converted problem's PPDDL names do not match its symbols");
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    const auto id = static_cast<SymbolId>(i);
    auto& table = symbols[id].isAction() ? actions_ : predicates_;
    table.emplace(lower(problem.symbol_names[i]), id);
  }
  for (std::size_t i = 0; i < problem.object_names.size(); ++i)
    objects_.emplace(lower(problem.object_names[i]), static_cast<ObjectIndex>(i));
  for (const std::string& p : ignored_predicates)
    ignored_.insert(lower(p));
}

std::optional<ObjectIndex> StateMapping::object(const std::string& name) const {
  const auto it = objects_.find(lower(name));
  if (it == objects_.end())
    return std::nullopt;
  return it->second;
}

ServerState StateMapping::toState(const xml::Element& e) const {
  if (e.name != "state")
    throw util::InputError("expected a <state> from the server, got <" + e.name + ">");
  const auto& symbols = problem_->domain.symbols;
  ServerState out;
  out.state = State(problem_->domain.objects.size());
  for (const xml::Element& c : e.children) {
    if (c.name == "is-goal") {
      out.is_goal = true;
    } else if (c.name == "atom") {
      const std::string predicate = c.childText("predicate");
      const auto it = predicates_.find(lower(predicate));
      if (it == predicates_.end()) {
        if (ignored_.count(lower(predicate)))
          continue;
        throw util::InputError("server state: unknown predicate \"" + predicate + "\" in " +
                               atomText(c));
      }
      std::vector<ObjectIndex> args;
      for (const xml::Element& t : c.children) {
        if (t.name != "term")
          continue;
        const std::optional<ObjectIndex> o = object(t.trimmedText());
        if (!o)
          throw util::InputError("server state: unknown object \"" + t.trimmedText() + "\" in " +
                                 atomText(c));
        args.push_back(*o);
      }
      if (static_cast<int>(args.size()) != symbols[it->second].arity)
        throw util::InputError("server state: " + atomText(c) + " has " +
                               std::to_string(args.size()) + " terms; \"" + predicate +
                               "\" takes " + std::to_string(symbols[it->second].arity));
      out.state.set(relational::makeAtom(it->second, args.data(), static_cast<int>(args.size())),
                    true);
    } else if (c.name == "fluent") {
      const std::string function = c.childText("function");
      if (lower(function) != "reward")
        throw util::InputError("server state: unknown function \"" + function +
                               "\" (only the reward fluent is supported)");
      out.reward = parseNumber(c.childText("value"), "server state: the reward");
      out.has_reward = true;
    } else {
      throw util::InputError("server state: unexpected <" + c.name + ">");
    }
  }
  out.state.derive(symbols);
  return out;
}

xml::Element StateMapping::toXml(const State& state, std::optional<double> reward,
                                 bool is_goal) const {
  const auto& symbols = problem_->domain.symbols;
  xml::Element e("state");
  if (is_goal)
    e.add("is-goal");
  for (relational::GroundAtom a : state.facts()) {
    const SymbolId s = relational::atomSymbol(a);
    if (symbols[s].isDerived())
      continue;
    xml::Element& atom = e.add("atom");
    atom.add("predicate", problem_->symbol_names[s]);
    for (int k = 0; k < symbols[s].arity; ++k)
      atom.add("term", problem_->object_names[relational::atomArg(a, k)]);
  }
  if (reward) {
    xml::Element& f = e.add("fluent");
    f.add("function", "reward");
    f.add("value", formatNumber(*reward));
  }
  return e;
}

xml::Element StateMapping::actMessage(const GroundAction& a) const {
  xml::Element act("act");
  xml::Element& action = act.add("action");
  action.add("name", problem_->symbol_names[a.symbol]);
  for (int k = 0; k < a.arity; ++k)
    action.add("term", problem_->object_names[a.args[k]]);
  return act;
}

std::string StateMapping::actionText(const GroundAction& a) const {
  std::string s = "(" + problem_->symbol_names[a.symbol];
  for (int k = 0; k < a.arity; ++k)
    s += " " + problem_->object_names[a.args[k]];
  return s + ")";
}

std::optional<GroundAction> StateMapping::toAction(const xml::Element& act) const {
  const xml::Element* action = act.child("action");
  if (act.name != "act" || action == nullptr || !action->has("name"))
    return std::nullopt;
  const auto it = actions_.find(lower(action->childText("name")));
  if (it == actions_.end())
    return std::nullopt;
  GroundAction a;
  a.symbol = it->second;
  int arity = 0;
  for (const xml::Element& t : action->children) {
    if (t.name != "term")
      continue;
    const std::optional<ObjectIndex> o = object(t.trimmedText());
    if (!o || arity >= relational::kMaxArity)
      return std::nullopt;
    a.args[arity++] = *o;
  }
  if (arity != problem_->domain.symbols[a.symbol].arity)
    return std::nullopt;
  a.arity = static_cast<std::uint8_t>(arity);
  return a;
}

std::vector<std::string> staticPredicates(const relational::io::ppddl::Domain& domain,
                                          const relational::io::ConvertedProblem& problem) {
  std::unordered_set<std::string> known;
  for (std::size_t i = 0; i < problem.symbol_names.size(); ++i)
    if (!problem.domain.symbols[static_cast<SymbolId>(i)].isAction())
      known.insert(lower(problem.symbol_names[i]));
  std::vector<std::string> out;
  for (const auto& p : domain.predicates)
    if (!known.count(lower(p.name)))
      out.push_back(p.name);
  return out;
}

}  // namespace nidplan::ippc
