// The rules file: rules of three sections (ACTION:, CONTEXT:, OUTCOMES:), the default rule,
// an optional `#rules = N` header, comments kept with the rule that follows them.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "nidplan/relational/io/libprada_form.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/relational/io/read_limits.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

namespace {

using util::LineLexer;
using util::SourceLocation;
using util::Token;

constexpr double kProbabilityTolerance = 5e-3;  // files print probabilities with few digits

enum class Section { None, Action, Context, Outcomes };

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

// "#rules = 12", "# rules = 12": the comment without its spaces, if it is a count header
std::optional<std::string> countHeader(const std::string& comment) {
  std::string s;
  for (char c : comment)
    if (!std::isspace(static_cast<unsigned char>(c)))
      s += c;
  if (s.rfind("#rules=", 0) != 0)
    return std::nullopt;
  return s.substr(7);
}

std::optional<Section> sectionKeyword(const LineLexer& lex) {
  const Token& t = lex.peek();
  if (t.kind != Token::Kind::Word || !lex.peek(1).is(":"))
    return std::nullopt;
  if (t.text == "ACTION")
    return Section::Action;
  if (t.text == "CONTEXT")
    return Section::Context;
  if (t.text == "OUTCOMES")
    return Section::Outcomes;
  return std::nullopt;
}

class RulesReader {
 public:
  RulesReader(const std::string& file, const SymbolTable& symbols, ObjectTable& objects,
              NewObjects policy, std::size_t max_rules)
      : file_(file), symbols_(symbols), objects_(objects), policy_(policy), max_rules_(max_rules) {}

  RuleSet read(const std::string& text) {
    int number = 0;
    for (const std::string& line : util::textLines(text)) {
      ++number;
      const std::string t = trim(line);
      if (!t.empty() && t[0] == '#') {
        if (auto count = countHeader(t))
          countLine(*count, number);
        else
          comments_.push_back(t);
        continue;
      }
      LineLexer lex(line, SourceLocation{file_, number, 0});
      if (lex.atEnd())
        continue;
      if (auto s = sectionKeyword(lex)) {
        startSection(*s, lex);
        lex.next();
        lex.next();
        if (lex.atEnd())
          continue;  // the section's content follows on the next lines
      }
      content(lex);
    }
    finishRule(SourceLocation{file_, number + 1, 0});
    // libPRADA reads as many rules as the header says, so a file holding another number
    // (truncated, or edited without its header) would mean something else there.
    if (header_line_ > 0 && header_count_ != set_.rules.size())
      throw util::InputError(SourceLocation{file_, header_line_, 0},
                             "the header says " + std::to_string(header_count_) +
                                 " rules, but the file holds " + std::to_string(set_.rules.size()) +
                                 " (the default rule counts); correct or remove the header");
    set_.trailing_comments = comments_;
    set_.reindex();
    return std::move(set_);
  }

 private:
  void countLine(const std::string& value, int line) {
    const SourceLocation where{file_, line, 0};
    if (header_line_ > 0)
      throw util::InputError(where, "a second '#rules = N' header (the first is at line " +
                                        std::to_string(header_line_) + ")");
    const bool digits =
        !value.empty() && value.size() <= 9 &&
        std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits)
      throw util::InputError(
          where, "the '#rules = N' header needs a whole number N, found '" + value + "'");
    header_line_ = line;
    header_count_ = std::stoul(value);
  }

  void startSection(Section s, const LineLexer& lex) {
    const Section expected = section_ == Section::None      ? Section::Action
                             : section_ == Section::Action  ? Section::Context
                             : section_ == Section::Context ? Section::Outcomes
                                                            : Section::Action;
    if (s != expected) {
      if (s == Section::Action && section_ != Section::None)
        lex.fail("rule started at line " + std::to_string(rule_.where.line) +
                 " has no OUTCOMES: section");
      const char* names[] = {"", "ACTION:", "CONTEXT:", "OUTCOMES:"};
      lex.fail(std::string("expected ") + names[static_cast<int>(expected)] + ", found " +
               names[static_cast<int>(s)]);
    }
    if (s == Section::Action) {
      finishRule(lex.here());
      if (set_.rules.size() >= max_rules_)
        lex.fail(beyondBoundMessage(max_rules_, "rules", "relational::io::kMaxRules"));
      rule_ = Rule();
      scope_ = VariableScope();
      rule_.where = lex.here();
      rule_.comments = std::move(comments_);
      comments_.clear();
      has_action_ = false;
      has_noise_ = false;
      empty_context_ = false;
    }
    if (s == Section::Context && !has_action_)
      lex.fail("the ACTION: section is empty");
    section_ = s;
  }

  LiteralSyntax syntax() {
    return LiteralSyntax{symbols_, objects_, policy_ == NewObjects::Add, &scope_};
  }

  void content(LineLexer& lex) {
    switch (section_) {
      case Section::None:
        lex.fail("expected ACTION: to start a rule, found " + util::describe(lex.peek()));
      case Section::Action:
        action(lex);
        return;
      case Section::Context:
        context(lex);
        return;
      case Section::Outcomes:
        outcome(lex);
        return;
    }
  }

  void action(LineLexer& lex) {
    if (has_action_)
      lex.fail("a rule has one action; found a second line in ACTION:");
    const Token t = lex.peek();
    if (t.kind == Token::Kind::Word && t.text == kDefaultActionName) {
      lex.next();
      lex.expect("(", "'(' after default");
      lex.expect(")", "')': the default rule takes no arguments");
      rule_.is_default = true;
    } else {
      rule_.action = parseLiteral(lex, syntax(), LiteralRole::Action);
      for (int i = 0; i < rule_.action.arity; ++i)
        for (int j = 0; j < i; ++j)
          if (rule_.action.args[i].variable && rule_.action.args[i] == rule_.action.args[j])
            lex.failAt(t,
                       "an action's variables must be distinct (they stand for distinct objects)");
    }
    if (!lex.atEnd())
      lex.fail("unexpected " + util::describe(lex.peek()) + " after the action");
    has_action_ = true;
  }

  void context(LineLexer& lex) {
    if (lex.peek().is("-") && lex.peek(1).is("-")) {
      // "--": the empty context
      lex.next();
      lex.next();
      if (!lex.atEnd())
        lex.fail("'--' stands alone (it means: empty context)");
      empty_context_ = true;
      return;
    }
    if (rule_.is_default)
      lex.fail("the default rule has an empty context ('--')");
    if (empty_context_)
      lex.fail("the context was declared empty ('--') above");
    while (!lex.atEnd()) {
      rule_.context.push_back(parseLiteral(lex, syntax(), LiteralRole::Context));
      lex.accept(",");  // libPRADA may separate literals by commas
    }
  }

  void outcome(LineLexer& lex) {
    if (lex.peek().is("=")) {
      // "= REWARD x" belongs to the outcome above it
      const Token eq = lex.next();
      if (rule_.outcomes.empty() || last_was_noise_)
        lex.failAt(eq, "a reward line follows the outcome it belongs to");
      if (rule_.outcomes.back().reward)
        lex.failAt(eq, "a second reward line for this outcome: an outcome's reward is given once");
      if (lex.peek().kind == Token::Kind::Word && lex.peek().text == "REWARD")
        lex.next();
      rule_.outcomes.back().reward = lex.expectNumber("the outcome's reward");
      if (!lex.atEnd())
        lex.fail("unexpected " + util::describe(lex.peek()));
      return;
    }
    const Token pt = lex.peek();
    const double p = lex.expectNumber("an outcome's probability");
    if (!(p >= 0.0 && p <= 1.0 + kProbabilityTolerance))
      lex.failAt(pt, "a probability lies in [0, 1]");
    if (lex.accept("<noise>")) {
      if (has_noise_)
        lex.failAt(pt, "a rule has at most one noise outcome");
      if (!lex.atEnd())
        lex.fail("the noise outcome lists no literals");
      rule_.noise_probability = p;
      has_noise_ = true;
      last_was_noise_ = true;
      return;
    }
    last_was_noise_ = false;
    Outcome o;
    o.probability = p;
    if (lex.accept("<no-change>")) {
      if (!lex.atEnd())
        lex.fail("<no-change> lists no literals");
    } else {
      if (lex.atEnd())
        lex.fail("expected the outcome's literals, <no-change> or <noise>");
      const std::vector<int> known = knownVariables();
      while (!lex.atEnd()) {
        const Token lt = lex.peek();
        Literal l = parseLiteral(lex, syntax(), LiteralRole::Outcome);
        for (int i = 0; i < l.arity; ++i) {
          const Term& a = l.args[i];
          if (a.variable && std::find(known.begin(), known.end(), a.index) == known.end())
            lex.failAt(lt, "variable " + scope_.names()[a.index] +
                               " is neither an action argument nor in the context");
        }
        o.changes.push_back(l);
        lex.accept(",");
      }
    }
    if (rule_.is_default && !o.changes.empty())
      lex.failAt(pt, "the default rule's outcomes change nothing (<no-change>, <noise>)");
    rule_.outcomes.push_back(std::move(o));
  }

  std::vector<int> knownVariables() const {
    std::vector<int> vars;
    if (!rule_.is_default)
      collectVariables(rule_.action, vars);
    for (const Literal& l : rule_.context)
      collectVariables(l, vars);
    return vars;
  }

  void finishRule(const SourceLocation& where) {
    if (section_ == Section::None)
      return;
    if (section_ != Section::Outcomes)
      throw util::InputError(where, "rule started at line " + std::to_string(rule_.where.line) +
                                        " ends before its OUTCOMES: section");
    const double sum = rule_.probabilityTotal();
    if (rule_.outcomes.empty() && !has_noise_)
      throw util::InputError(rule_.where, "rule has no outcomes");
    if (sum > 1.0 + kProbabilityTolerance)
      throw util::InputError(rule_.where,
                             "outcome probabilities sum to " + formatShort(sum) + " > 1");
    if (has_noise_ && sum < 1.0 - kProbabilityTolerance)
      throw util::InputError(rule_.where, "outcome probabilities sum to " + formatShort(sum) +
                                              " < 1 (with a noise outcome given)");
    if (!has_noise_)
      rule_.noise_probability = std::max(0.0, 1.0 - sum);
    if (rule_.is_default && has_default_)
      throw util::InputError(rule_.where, "a second default rule");
    has_default_ = has_default_ || rule_.is_default;
    rule_.variable_names = scope_.names();
    // indexed once, at the end: indexing after every rule made reading quadratic in the rules
    set_.rules.push_back(std::move(rule_));
    section_ = Section::None;
  }

  std::string file_;
  const SymbolTable& symbols_;
  ObjectTable& objects_;
  NewObjects policy_;
  std::size_t max_rules_;
  RuleSet set_;
  bool has_default_ = false;
  Rule rule_;
  VariableScope scope_;
  Section section_ = Section::None;
  std::vector<std::string> comments_;
  bool has_action_ = false;
  bool has_noise_ = false;
  bool empty_context_ = false;
  bool last_was_noise_ = false;
  int header_line_ = 0;  // the `#rules = N` header's line, 0 if there is none
  std::size_t header_count_ = 0;
};

}  // namespace

RuleSet readRules(const std::string& text, const std::string& file, const SymbolTable& symbols,
                  ObjectTable& objects, NewObjects policy, std::size_t max_rules) {
  return RulesReader(file, symbols, objects, policy, max_rules).read(text);
}

std::string writeRules(const RuleSet& set, const SymbolTable& symbols, const ObjectTable& objects) {
  for (const Rule& r : set.rules)
    if (!r.parts.empty())
      throw util::InputError(r.where,
                             "this action's conditional effects are kept factored (too many "
                             "conditions to split into rules), which libPRADA's rule files cannot "
                             "write; nidplan plans the PPDDL files directly");
  std::string out = "#rules = " + std::to_string(set.rules.size()) + "\n";
  for (std::size_t k = 0; k < set.rules.size(); ++k) {
    const PradaRule prada = toPradaForm(set.rules[k]);
    const Rule& r = prada.rule;
    if (!prada.fits) {
      // written all the same: nidplan reads it, and the file is right in everything else
      const std::string from = r.where.file.empty() ? "" : ", read from " + r.where.str();
      std::fprintf(stderr,
                   "nidplan: warning: rule %zu (%s%s) has more than %d variables; libPRADA "
                   "cannot read it, so it keeps its own variable names\n",
                   k + 1, formatLiteral(r.action, symbols, objects, r.variable_names).c_str(),
                   from.c_str(), kPradaVariables);
    }
    out += "\n";
    for (const std::string& c : r.comments)
      out += c + "\n";
    out += "ACTION:\n  ";
    out += r.is_default ? std::string(kDefaultActionName) + "()"
                        : formatLiteral(r.action, symbols, objects, r.variable_names);
    out += "\nCONTEXT:\n  ";
    if (r.context.empty())
      out += "--";
    for (std::size_t i = 0; i < r.context.size(); ++i)
      out += (i ? " " : "") + formatLiteral(r.context[i], symbols, objects, r.variable_names);
    out += "\nOUTCOMES:\n";
    for (const Outcome& o : r.outcomes) {
      out += "  " + formatNumber(o.probability);
      if (o.changes.empty())
        out += " <no-change>";
      for (const Literal& l : o.changes)
        out += " " + formatLiteral(l, symbols, objects, r.variable_names);
      out += "\n";
      if (o.reward)
        out += "  = REWARD " + formatNumber(*o.reward) + "\n";
    }
    out += "  " + formatNumber(r.noise_probability) + " <noise>\n";
  }
  if (!set.trailing_comments.empty())
    out += "\n";
  for (const std::string& c : set.trailing_comments)
    out += c + "\n";
  return out;
}

std::string format(const Literal& lit, const SymbolTable& symbols, const ObjectTable& objects,
                   const std::vector<std::string>& variable_names) {
  return formatLiteral(lit, symbols, objects, variable_names);
}

}  // namespace nidplan::relational::io
