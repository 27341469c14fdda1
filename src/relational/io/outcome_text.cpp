#include "nidplan/relational/io/outcome_text.h"

#include <algorithm>
#include <cctype>
#include <functional>

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/error.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

std::vector<Literal> readOutcomeOf(const Rule& rule, const std::string& text,
                                   const SymbolTable& symbols) {
  // The rules reader on a one-rule text, so that variables and syntax mean the same as in the
  // rule itself.
  std::string action = symbols[rule.action.symbol].name + "(";
  for (int i = 0; i < rule.action.arity; ++i) {
    const Term& t = rule.action.args[i];
    action += (i ? " " : "") + (t.variable ? rule.variable_names[t.index] : std::string("?"));
  }
  action += ")";
  std::string context;
  ObjectTable objects;
  for (const Literal& l : rule.context)
    context += " " + format(l, symbols, objects, rule.variable_names);
  const std::string probe = "ACTION:\n  " + action + "\nCONTEXT:\n " +
                            (context.empty() ? " --" : context) + "\nOUTCOMES:\n  1 " + text + "\n";
  const RuleSet one = readRules(probe, "outcome '" + text + "'", symbols, objects);
  if (one.rules.size() != 1 || one.rules[0].outcomes.empty())  // "<noise>" is no outcome
    throw util::InputError("outcome '" + text + "': not one outcome of literals");
  return one.rules[0].outcomes[0].changes;
}

std::optional<std::size_t> findOutcome(const Rule& rule, const std::vector<Literal>& changes) {
  for (std::size_t i = 0; i < rule.outcomes.size(); ++i) {
    const std::vector<Literal>& have = rule.outcomes[i].changes;
    if (have.size() == changes.size() &&
        std::all_of(have.begin(), have.end(), [&](const Literal& l) {
          return std::find(changes.begin(), changes.end(), l) != changes.end();
        }))
      return i;
  }
  return std::nullopt;
}

namespace {

bool wordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Calls f(piece, is_word) for the text cut into words and what lies between them.
template <class F>
void forEachWord(const std::string& text, F&& f) {
  for (std::size_t i = 0; i < text.size();) {
    std::size_t j = i;
    const bool word = wordChar(text[i]);
    while (j < text.size() && wordChar(text[j]) == word)
      ++j;
    f(text.substr(i, j - i), word);
    i = j;
  }
}

// The variable names of an outcome text, in order of first appearance.
std::vector<std::string> variablesOf(const std::string& text) {
  std::vector<std::string> names;
  forEachWord(text, [&](const std::string& w, bool word) {
    if (word && isVariableName(w) && std::find(names.begin(), names.end(), w) == names.end())
      names.push_back(w);
  });
  return names;
}

// The text with the names `from` replaced by `to`.
std::string renamed(const std::string& text, const std::vector<std::string>& from,
                    const std::vector<std::string>& to) {
  std::string out;
  forEachWord(text, [&](const std::string& w, bool word) {
    const auto at = word ? std::find(from.begin(), from.end(), w) : from.end();
    out += at == from.end() ? w : to[static_cast<std::size_t>(at - from.begin())];
  });
  return out;
}

// The text's literals as the rules reader parses them, each variable numbered in order of first
// appearance (any name allowed): every literal is checked (symbol, arity, syntax), also those
// the relaxed match below may leave out. util::InputError naming the text.
// Empty if a literal names a constant (see below).
std::vector<Literal> parseOutcomeText(const std::string& text, const SymbolTable& symbols,
                                      VariableScope& scope) {
  ObjectTable objects;
  const LiteralSyntax syntax{symbols, objects, true, &scope};
  util::LineLexer lex(text, util::SourceLocation{"outcome '" + text + "'", 1, 0});
  std::vector<Literal> out;
  while (!lex.atEnd())
    out.push_back(parseLiteral(lex, syntax, LiteralRole::Outcome));
  for (const Literal& l : out)
    for (int i = 0; i < l.arity; ++i)
      if (!l.args[i].variable)
        return {};  // constants: matched by the reader only (their objects are the rule set's)
  return out;
}

// Whether the literal is one of the rule's context: a change to what the context already makes
// true is none.
bool inContext(const Rule& rule, const Literal& l) {
  return std::find(rule.context.begin(), rule.context.end(), l) != rule.context.end();
}

// The relaxed match (see the header): the text's free variables assigned one to one to the
// rule's references, as many left out with their literals as the rule has references too few,
// the changes the context already makes true dropped; the rest must be an outcome exactly and
// keep a literal over the action's arguments alone.
// `*parsed`: the text was read here (it has no constants), so it is well formed.
std::optional<std::pair<std::size_t, std::vector<Literal>>> matchRelaxed(const Rule& rule,
                                                                         const std::string& text,
                                                                         const SymbolTable& symbols,
                                                                         bool* parsed) {
  *parsed = false;
  if (text.find("<no-change>") != std::string::npos)
    return std::nullopt;  // the reader's word for an empty outcome: matched exactly or not at all
  VariableScope scope;
  const std::vector<Literal> literals = parseOutcomeText(text, symbols, scope);
  *parsed = !literals.empty();
  if (literals.empty())
    return std::nullopt;
  const std::vector<std::string>& names = scope.names();
  // text variable -> rule variable: the action's by name; the others are free
  std::vector<int> to_rule(names.size(), -1);
  std::vector<int> free;  // text variable numbers
  for (std::size_t v = 0; v < names.size(); ++v) {
    bool used = false;
    for (const Literal& l : literals)
      for (int i = 0; i < l.arity; ++i)
        used = used || l.args[i].index == v;
    if (!used)
      continue;  // VariableScope numbers X..U first, whether they appear or not
    for (int a : rule.actionVariables())
      if (rule.variable_names[a] == names[v])
        to_rule[v] = a;
    if (to_rule[v] < 0)
      free.push_back(static_cast<int>(v));
  }
  const std::vector<int> deictic = rule.deicticVariables();
  const std::size_t drops = free.size() > deictic.size() ? free.size() - deictic.size() : 0;
  auto tryAssignment = [&]() -> std::optional<std::pair<std::size_t, std::vector<Literal>>> {
    std::vector<Literal> candidate;
    bool on_arguments = false;
    for (const Literal& l : literals) {
      Literal mapped = l;
      bool kept = true, only_arguments = true;
      for (int i = 0; i < l.arity; ++i) {
        const int r = to_rule[l.args[i].index];
        kept = kept && r >= 0;
        if (r >= 0)
          mapped.args[i].index = static_cast<std::uint16_t>(r);
        only_arguments =
            only_arguments && std::find(free.begin(), free.end(), l.args[i].index) == free.end();
      }
      if (!kept || inContext(rule, mapped))
        continue;
      on_arguments = on_arguments || only_arguments;
      candidate.push_back(mapped);
    }
    if (!on_arguments)
      return std::nullopt;
    if (const auto k = findOutcome(rule, candidate))
      return std::make_pair(*k, rule.outcomes[*k].changes);
    return std::nullopt;
  };
  // which free variables are left out (a choice of `drops` of them), then an injective
  // assignment of the others to the references, in order
  std::vector<char> dropped(free.size(), 0);
  std::fill(dropped.end() - static_cast<std::ptrdiff_t>(drops), dropped.end(), 1);
  do {
    std::function<std::optional<std::pair<std::size_t, std::vector<Literal>>>(std::size_t)> assign =
        [&](std::size_t i) -> std::optional<std::pair<std::size_t, std::vector<Literal>>> {
      if (i == free.size())
        return tryAssignment();
      if (dropped[i]) {
        to_rule[free[i]] = -1;
        return assign(i + 1);
      }
      for (int d : deictic) {
        bool taken = false;
        for (std::size_t j = 0; j < i; ++j)
          taken = taken || (!dropped[j] && to_rule[free[j]] == d);
        if (taken)
          continue;
        to_rule[free[i]] = d;
        if (auto m = assign(i + 1))
          return m;
      }
      return std::nullopt;
    };
    if (auto m = assign(0))
      return m;
  } while (std::next_permutation(dropped.begin(), dropped.end()));
  return std::nullopt;
}

}  // namespace

std::optional<std::pair<std::size_t, std::vector<Literal>>> matchOutcome(
    const Rule& rule, const std::string& text, const SymbolTable& symbols) {
  std::vector<std::string> action_names, deictic_names;
  for (int v : rule.actionVariables())
    action_names.push_back(rule.variable_names[v]);
  for (int v : rule.deicticVariables())
    deictic_names.push_back(rule.variable_names[v]);
  // the text's variables that are not the action's: to be matched to the rule's references
  std::vector<std::string> free;
  for (const std::string& v : variablesOf(text))
    if (std::find(action_names.begin(), action_names.end(), v) == action_names.end())
      free.push_back(v);
  std::optional<util::InputError> first_error;  // of the text as written
  bool any_read = false;
  auto attempt = [&](const std::string& candidate)
      -> std::optional<std::pair<std::size_t, std::vector<Literal>>> {
    try {
      std::vector<Literal> changes = readOutcomeOf(rule, candidate, symbols);
      any_read = true;
      if (const auto k = findOutcome(rule, changes))
        return std::make_pair(*k, std::move(changes));
    } catch (const util::InputError& e) {
      if (!first_error)
        first_error = e;
    }
    return std::nullopt;
  };
  if (auto m = attempt(text))  // the names as they are
    return m;
  // injective assignments of the free variables to the rule's references, in order
  std::vector<int> pick(free.size(), 0);
  std::function<std::optional<std::pair<std::size_t, std::vector<Literal>>>(std::size_t)> assign =
      [&](std::size_t i) -> std::optional<std::pair<std::size_t, std::vector<Literal>>> {
    if (i == free.size()) {
      std::vector<std::string> to;
      for (int p : pick)
        to.push_back(deictic_names[static_cast<std::size_t>(p)]);
      return attempt(renamed(text, free, to));
    }
    for (std::size_t d = 0; d < deictic_names.size(); ++d) {
      if (std::find(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(i),
                    static_cast<int>(d)) != pick.begin() + static_cast<std::ptrdiff_t>(i))
        continue;
      pick[i] = static_cast<int>(d);
      if (auto m = assign(i + 1))
        return m;
    }
    return std::nullopt;
  };
  if (!free.empty() && free.size() <= deictic_names.size())
    if (auto m = assign(0))
      return m;
  // A learned rule may say less than the text: the relaxed match. Its parse checks every
  // literal, so a broken text is reported even where some renaming read part of it.
  bool parsed = false;
  if (auto m = matchRelaxed(rule, text, symbols, &parsed))
    return m;
  if (!any_read && !parsed && first_error)
    throw *first_error;  // nothing reads: the text itself is broken
  return std::nullopt;
}

}  // namespace nidplan::relational::io
