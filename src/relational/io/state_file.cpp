// The state file: an optional object list `[61 62 63]`, then the literals that hold.

#include <algorithm>
#include <cmath>
#include <set>

#include "nidplan/relational/io/prada_files.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

using util::LineLexer;
using util::SourceLocation;
using util::Token;

State readState(const std::string& text, const std::string& file, const SymbolTable& symbols,
                ObjectTable& objects, NewObjects policy, int first_line) {
  int number = first_line - 1;
  bool listed = false;  // an object list was given: every object must be on it
  bool any_literal = false;
  struct Pending {
    Literal lit;
    SourceLocation where;
  };
  std::vector<Pending> literals;
  ObjectTable& table = objects;
  for (const std::string& line : util::textLines(text)) {
    ++number;
    LineLexer lex(line, SourceLocation{file, number, 0});
    if (lex.atEnd())
      continue;
    if (lex.peek().is("[")) {
      if (listed)
        lex.fail("a second object list");
      if (any_literal)
        lex.fail("the object list comes before the literals");
      lex.next();
      std::set<std::string> seen;
      while (!lex.accept("]")) {
        const Token t = lex.peek();
        if (lex.atEnd())
          lex.fail("expected ']' to close the object list");
        if (t.kind != Token::Kind::Word && t.kind != Token::Kind::Number)
          lex.fail("expected an object name, found " + util::describe(t));
        if (t.kind == Token::Kind::Word && isVariableName(t.text))
          lex.failAt(t, "object names start with a lower-case letter or a digit");
        lex.next();
        if (!table.find(t.text) && policy == NewObjects::Reject)
          lex.failAt(t, "unknown object '" + t.text + "'");
        if (!seen.insert(t.text).second)
          lex.failAt(t, "object '" + t.text + "' is listed twice");
        internObject(table, t, lex);
        lex.accept(",");
      }
      listed = true;
    }
    LiteralSyntax syn{symbols, table, !listed && policy == NewObjects::Add, nullptr};
    while (!lex.atEnd()) {
      const SourceLocation where = lex.here();
      literals.push_back({parseLiteral(lex, syn, LiteralRole::State), where});
      any_literal = true;
      lex.accept(",");
    }
  }
  State state(table.size());
  const Substitution none;
  for (const Pending& p : literals) {
    if (symbols[p.lit.symbol].isDerived())
      continue;  // recomputed below
    const GroundAtom a = groundAtom(p.lit, none);
    if (p.lit.isBinary()) {
      state.set(a, true);
    } else {
      if (state.hasValue(a) && state.value(a) != p.lit.value)
        throw util::InputError(
            p.where, "a second, different value for " + formatLiteral(p.lit, symbols, table, {}));
      state.setValue(a, p.lit.value);
    }
  }
  state.derive(symbols);
  return state;
}

namespace {

Literal atomLiteral(GroundAtom a, const SymbolTable& symbols) {
  Literal l;
  l.symbol = atomSymbol(a);
  l.arity = static_cast<std::uint8_t>(symbols[l.symbol].arity);
  for (int i = 0; i < l.arity; ++i)
    l.args[i] = Term::object(atomArg(a, i));
  return l;
}

}  // namespace

std::string writeStateLiterals(const State& state, const SymbolTable& symbols,
                               const ObjectTable& objects) {
  const State p = state.primitivePart(symbols);
  std::vector<std::string> lits;
  for (GroundAtom a : p.facts())
    lits.push_back(formatLiteral(atomLiteral(a, symbols), symbols, objects, {}));
  for (const auto& [a, v] : p.values()) {
    Literal l = atomLiteral(a, symbols);
    l.relation = Relation::Equal;
    l.value = v;
    lits.push_back(formatLiteral(l, symbols, objects, {}));
  }
  std::string out;
  for (std::size_t i = 0; i < lits.size(); ++i)
    out += (i ? " " : "") + lits[i];
  return out;
}

std::string writeState(const State& state, const SymbolTable& symbols, const ObjectTable& objects) {
  std::string out = "[";
  for (std::size_t i = 0; i < objects.size(); ++i)
    out += (i ? " " : "") + objects.name(static_cast<ObjectIndex>(i));
  return out + "]\n" + writeStateLiterals(state, symbols, objects) + "\n";
}

std::string writePradaState(const State& state, const SymbolTable& symbols,
                            const ObjectTable& objects) {
  return writeStateLiterals(state, symbols, objects) + "\n";
}

std::string writeStateChange(const State& before, const State& after, const SymbolTable& symbols,
                             const ObjectTable& objects) {
  const State b = before.primitivePart(symbols), a = after.primitivePart(symbols);
  std::vector<std::string> lits;
  // both fact lists are sorted: a merge finds what became true and what became false
  std::size_t i = 0, j = 0;
  while (i < b.facts().size() || j < a.facts().size()) {
    if (j == a.facts().size() || (i < b.facts().size() && b.facts()[i] < a.facts()[j])) {
      Literal l = atomLiteral(b.facts()[i++], symbols);
      l.relation = Relation::False;
      lits.push_back(formatLiteral(l, symbols, objects, {}));
    } else if (i == b.facts().size() || a.facts()[j] < b.facts()[i]) {
      lits.push_back(formatLiteral(atomLiteral(a.facts()[j++], symbols), symbols, objects, {}));
    } else {
      ++i, ++j;
    }
  }
  for (const auto& [atom, v] : a.values())
    if (!b.hasValue(atom) || b.value(atom) != v) {
      Literal l = atomLiteral(atom, symbols);
      l.relation = Relation::Equal;
      l.value = v;
      lits.push_back(formatLiteral(l, symbols, objects, {}));
    }
  for (const auto& [atom, v] : b.values())
    if (!a.hasValue(atom)) {  // unset: 0, libPRADA's convention
      Literal l = atomLiteral(atom, symbols);
      l.relation = Relation::Equal;
      l.value = 0.0;
      lits.push_back(formatLiteral(l, symbols, objects, {}));
    }
  std::string out;
  for (std::size_t k = 0; k < lits.size(); ++k)
    out += (k ? " " : "") + lits[k];
  return out.empty() ? "<no-change>" : out;
}

namespace {

// A goal that asks a binary literal to be both true and false, or a function to take two
// values, can never be reached; saying so at the second literal beats a planner that searches
// for it until its budget runs out.
void refuseContradiction(const std::vector<Literal>& so_far, const Literal& l, const Token& at,
                         const LineLexer& lex) {
  for (const Literal& o : so_far) {
    if (o.symbol != l.symbol || o.arity != l.arity ||
        !std::equal(o.args.begin(), o.args.begin() + o.arity, l.args.begin()))
      continue;
    const bool clash = l.isBinary() ? o.isBinary() && o.positive() != l.positive()
                                    : o.relation == Relation::Equal &&
                                          l.relation == Relation::Equal && o.value != l.value;
    if (clash)
      lex.failAt(at,
                 "the goal contradicts itself: this literal and an earlier one cannot both "
                 "hold");
  }
}

}  // namespace

Goal readGoal(const std::string& text, const std::string& file, const SymbolTable& symbols,
              ObjectTable& objects, NewObjects policy) {
  int number = 0;
  Goal goal;
  bool have_type = false;
  bool have_count = false;
  bool have_reward = false;
  std::optional<std::pair<int, SourceLocation>> count;
  SourceLocation type_where{file, 0, 0};
  LiteralSyntax syn{symbols, objects, policy == NewObjects::Add, nullptr};
  for (const std::string& line : util::textLines(text)) {
    ++number;
    LineLexer lex(line, SourceLocation{file, number, 0});
    if (lex.atEnd())
      continue;
    if (!have_type) {
      type_where = lex.here();
      const Token t = lex.peek();
      const double code =
          lex.expectNumber("the reward type (0 = one literal, 1 = a list of literals)");
      if (code == 0)
        goal.kind = Goal::Kind::Literal;
      else if (code == 1)
        goal.kind = Goal::Kind::LiteralList;
      else
        lex.failAt(t, "reward type " + formatNumber(code) +
                          " is not supported (0 = one literal, 1 = a list of literals)");
      have_type = true;
      if (lex.atEnd())
        continue;
    }
    if (goal.kind == Goal::Kind::LiteralList && !have_count && goal.literals.empty() &&
        lex.peek().kind == Token::Kind::Number && lex.peek(1).kind == Token::Kind::End) {
      // libPRADA's writer puts the number of literals on a line of its own
      const SourceLocation where = lex.here();
      const Token t = lex.peek();
      const double n = lex.expectNumber("a count");
      if (n < 0 || n > 1e6 || n != std::floor(n))
        lex.failAt(t,
                   "the count line must be a whole number of literals, found " + formatNumber(n));
      count = {{static_cast<int>(n), where}};
      have_count = true;
      continue;
    }
    if (lex.peek().is("=")) {
      // nidplan's extension: "= REWARD x", the reward paid on reaching the goal (PPDDL's
      // :goal-reward); without it the goal is worth 1
      const Token eq = lex.peek();
      if (have_reward)
        lex.failAt(eq, "a second '= REWARD' line: the goal's reward is given once");
      lex.next();
      if (lex.peek().kind == Token::Kind::Word && lex.peek().text == "REWARD")
        lex.next();
      goal.reward = lex.expectNumber("the goal's reward");
      have_reward = true;
      if (!lex.atEnd())
        lex.fail("unexpected " + util::describe(lex.peek()));
      continue;
    }
    while (!lex.atEnd()) {
      const Token first = lex.peek();
      Literal l = parseLiteral(lex, syn, LiteralRole::Goal);
      refuseContradiction(goal.literals, l, first, lex);
      goal.literals.push_back(l);
      lex.accept(",");
    }
  }
  if (!have_type)
    throw util::InputError(SourceLocation{file, 1, 0},
                           "empty reward file: expected the reward type");
  if (goal.literals.empty())
    throw util::InputError(type_where, "the reward names no literal");
  if (goal.kind == Goal::Kind::Literal && goal.literals.size() != 1)
    throw util::InputError(type_where, "reward type 0 takes exactly one literal, found " +
                                           std::to_string(goal.literals.size()));
  if (count && static_cast<std::size_t>(count->first) != goal.literals.size())
    throw util::InputError(count->second, "the count line says " + std::to_string(count->first) +
                                              " literals, the file has " +
                                              std::to_string(goal.literals.size()));
  return goal;
}

std::string writeGoal(const Goal& goal, const SymbolTable& symbols, const ObjectTable& objects) {
  std::string out = std::to_string(static_cast<int>(goal.kind)) + "\n";
  for (const Literal& l : goal.literals)
    out += formatLiteral(l, symbols, objects, {}) + "\n";
  if (goal.reward != 1.0)
    out += "= REWARD " + formatNumber(goal.reward) + "\n";
  return out;
}

}  // namespace nidplan::relational::io
