#pragma once
// A direct interpreter of PPDDL's semantics (Younes & Littman 2004) over the syntax tree, with
// atoms as strings: the reference the converted NID rules are tested against. It shares no code
// with the converter.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "nidplan/relational/io/ppddl.h"
#include "nidplan/util/random.h"

namespace nidplan::testing {

namespace pp = relational::io::ppddl;

class PpddlInterpreter {
 public:
  using State = std::set<std::string>;  // "pred a b" for every true atom, static ones included

  PpddlInterpreter(const pp::Domain& d, const pp::Problem& p) : d_(d), p_(p) {
    for (const auto& t : d.types)
      parent_[t.name] = t.type;
    for (const auto& c : d.constants)
      objects_.push_back(c);
    for (const auto& o : p.objects)
      objects_.push_back(o);
  }

  State initial() const {
    State s;
    for (const auto& f : p_.init)
      s.insert(atom(f.predicate, f.args));
    return s;
  }

  const pp::Action* action(const std::string& name) const {
    for (const auto& a : d_.actions)
      if (a.name == name)
        return &a;
    return nullptr;
  }

  bool applicable(const State& s, const pp::Action& a, const std::vector<std::string>& args) const {
    Binding b = bind(a, args);
    return holds(a.precondition, s, b);
  }

  /// Samples the successor and the reward of the step.
  std::pair<State, double> sample(const State& s, const pp::Action& a,
                                  const std::vector<std::string>& args, util::Rng& rng) const {
    Binding b = bind(a, args);
    std::set<std::string> adds, dels;
    double reward = 0.0;
    collect(a.effect, s, b, rng, adds, dels, reward);
    State next = s;
    for (const auto& x : dels)
      next.erase(x);
    for (const auto& x : adds)
      next.insert(x);  // deletes first, then adds
    return {next, reward};
  }

  bool goal(const State& s) const {
    Binding b;
    return holds(p_.goal, s, b);
  }

 private:
  using Binding = std::map<std::string, std::string>;

  static std::string atom(const std::string& pred, const std::vector<std::string>& args) {
    std::string s = pred;
    for (const auto& a : args)
      s += " " + a;
    return s;
  }
  std::string atom(const std::string& pred, const std::vector<pp::Term>& terms,
                   const Binding& b) const {
    std::vector<std::string> args;
    for (const auto& t : terms)
      args.push_back(t.variable ? b.at(t.name) : t.name);
    return atom(pred, args);
  }
  Binding bind(const pp::Action& a, const std::vector<std::string>& args) const {
    Binding b;
    for (std::size_t i = 0; i < a.parameters.size(); ++i)
      b[a.parameters[i].name] = args[i];
    return b;
  }
  bool isA(std::string t, const std::string& wanted) const {
    while (true) {
      if (t == wanted || wanted == "object")
        return true;
      auto it = parent_.find(t);
      if (it == parent_.end() || it->second == t)
        return false;
      t = it->second;
    }
  }
  std::vector<std::string> ofType(const std::string& type) const {
    std::vector<std::string> out;
    for (const auto& o : objects_)
      if (isA(o.type, type))
        out.push_back(o.name);
    return out;
  }
  template <class F>
  void bindAll(const std::vector<pp::TypedName>& vars, std::size_t i, Binding& b, F&& f) const {
    if (i == vars.size()) {
      f();
      return;
    }
    for (const auto& o : ofType(vars[i].type)) {
      b[vars[i].name] = o;
      bindAll(vars, i + 1, b, f);
    }
    b.erase(vars[i].name);
  }

  bool holds(const pp::Formula& f, const State& s, Binding& b) const {
    using K = pp::Formula::Kind;
    switch (f.kind) {
      case K::True:
        return true;
      case K::Atom:
        return s.count(atom(f.predicate, f.args, b)) > 0;
      case K::Equal: {
        auto v = [&](const pp::Term& t) { return t.variable ? b.at(t.name) : t.name; };
        return v(f.args[0]) == v(f.args[1]);
      }
      case K::Not:
        return !holds(f.children[0], s, b);
      case K::And:
        for (const auto& c : f.children)
          if (!holds(c, s, b))
            return false;
        return true;
      case K::Or:
        for (const auto& c : f.children)
          if (holds(c, s, b))
            return true;
        return false;
      case K::Imply:
        return !holds(f.children[0], s, b) || holds(f.children[1], s, b);
      case K::Forall: {
        bool all = true;
        Binding inner = b;
        bindAll(f.variables, 0, inner, [&]() { all = all && holds(f.children[0], s, inner); });
        return all;
      }
      case K::Exists: {
        bool any = false;
        Binding inner = b;
        bindAll(f.variables, 0, inner, [&]() { any = any || holds(f.children[0], s, inner); });
        return any;
      }
    }
    return false;
  }

  void collect(const pp::Effect& e, const State& s, Binding& b, util::Rng& rng,
               std::set<std::string>& adds, std::set<std::string>& dels, double& reward) const {
    using K = pp::Effect::Kind;
    switch (e.kind) {
      case K::And:
        for (const auto& c : e.children)
          collect(c, s, b, rng, adds, dels, reward);
        break;
      case K::Add:
        adds.insert(atom(e.predicate, e.args, b));
        break;
      case K::Delete:
        dels.insert(atom(e.predicate, e.args, b));
        break;
      case K::Forall: {
        Binding inner = b;
        bindAll(e.variables, 0, inner,
                [&]() { collect(e.children[0], s, inner, rng, adds, dels, reward); });
        break;
      }
      case K::When:
        if (holds(e.condition[0], s, b))
          collect(e.children[0], s, b, rng, adds, dels, reward);
        break;
      case K::Probabilistic: {
        double u = rng.uniform();
        for (std::size_t i = 0; i < e.children.size(); ++i) {
          if (u < e.probabilities[i]) {
            collect(e.children[i], s, b, rng, adds, dels, reward);
            break;
          }
          u -= e.probabilities[i];
        }
        break;  // the rest of the mass: no change
      }
      case K::Reward:
        reward += e.amount;
        break;
    }
  }

  const pp::Domain& d_;
  const pp::Problem& p_;
  std::map<std::string, std::string> parent_;
  std::vector<pp::TypedName> objects_;
};

}  // namespace nidplan::testing
