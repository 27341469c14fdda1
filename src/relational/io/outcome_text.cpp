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
  return one.rules.at(0).outcomes.at(0).changes;
}

namespace {

// The same changes, in any order (an outcome lists each literal once).
bool sameChanges(const std::vector<Literal>& a, const std::vector<Literal>& b) {
  return a.size() == b.size() && std::all_of(a.begin(), a.end(), [&](const Literal& l) {
           return std::find(b.begin(), b.end(), l) != b.end();
         });
}

}  // namespace

std::optional<std::size_t> findOutcome(const Rule& rule, const std::vector<Literal>& changes) {
  for (std::size_t i = 0; i < rule.outcomes.size(); ++i)
    if (sameChanges(rule.outcomes[i].changes, changes))
      return i;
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

// The literals of an outcome text ("inhand(X) -on(X Y)"), as written: cut at blanks outside
// parentheses.
std::vector<std::string> literalsOf(const std::string& text) {
  std::vector<std::string> out;
  std::string piece;
  int depth = 0;
  for (char c : text) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (depth == 0 && std::isspace(static_cast<unsigned char>(c))) {
      if (!piece.empty())
        out.push_back(piece);
      piece.clear();
    } else {
      piece += c;
    }
  }
  if (!piece.empty())
    out.push_back(piece);
  return out;
}

// The text without its literals that mention any of `dropped`, and whether a literal over the
// action's arguments (and constants) alone is left.
std::pair<std::string, bool> withoutLiteralsOf(const std::string& text,
                                               const std::vector<std::string>& dropped,
                                               const std::vector<std::string>& action_names) {
  std::string kept;
  bool on_arguments = false;
  for (const std::string& literal : literalsOf(text)) {
    const std::vector<std::string> names = variablesOf(literal);
    auto among = [&](const std::vector<std::string>& set) {
      return [&set](const std::string& n) {
        return std::find(set.begin(), set.end(), n) != set.end();
      };
    };
    if (std::any_of(names.begin(), names.end(), among(dropped)))
      continue;
    on_arguments = on_arguments || std::all_of(names.begin(), names.end(), among(action_names));
    kept += (kept.empty() ? "" : " ") + literal;
  }
  return {kept, on_arguments};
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
  // Injective assignments of the free variables to the rule's references, in order; with
  // `drops` > 0, exactly that many free variables are instead left out with their literals
  // (the rule says nothing of those objects), if a literal over the action's arguments stays.
  std::vector<int> pick(free.size(), 0);  // -1: left out
  std::function<std::optional<std::pair<std::size_t, std::vector<Literal>>>(std::size_t, int)>
      assign = [&](std::size_t i,
                   int drops) -> std::optional<std::pair<std::size_t, std::vector<Literal>>> {
    if (i == free.size()) {
      if (drops > 0)
        return std::nullopt;
      std::vector<std::string> from, to, dropped;
      for (std::size_t k = 0; k < free.size(); ++k) {
        if (pick[k] < 0) {
          dropped.push_back(free[k]);
        } else {
          from.push_back(free[k]);
          to.push_back(deictic_names[static_cast<std::size_t>(pick[k])]);
        }
      }
      const auto [kept, on_arguments] = withoutLiteralsOf(text, dropped, action_names);
      if (!dropped.empty() && !on_arguments)
        return std::nullopt;
      return attempt(renamed(kept, from, to));
    }
    const auto used = [&](int d) {
      return std::find(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(i), d) !=
             pick.begin() + static_cast<std::ptrdiff_t>(i);
    };
    for (std::size_t d = 0; d < deictic_names.size(); ++d) {
      if (used(static_cast<int>(d)))
        continue;
      pick[i] = static_cast<int>(d);
      if (auto m = assign(i + 1, drops))
        return m;
    }
    if (drops > 0) {
      pick[i] = -1;
      if (auto m = assign(i + 1, drops - 1))
        return m;
    }
    return std::nullopt;
  };
  for (int drops = 0; drops <= static_cast<int>(free.size()); ++drops)
    if (!free.empty() && free.size() <= deictic_names.size() + static_cast<std::size_t>(drops))
      if (auto m = assign(0, drops))
        return m;
  if (!any_read && first_error)
    throw *first_error;  // no renaming reads: the text itself is broken
  return std::nullopt;
}

}  // namespace nidplan::relational::io
