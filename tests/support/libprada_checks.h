#pragma once
// What libPRADA's own readers demand of a file, checked on its text (as they read it, not as
// nidplan does): its rules reader knows only the variables X Y Z V W U and halts on a negated
// context literal before a positive one; it names objects by numbers only; its planning
// demo's state reader halts on an object-list line. Each check returns what it found wrong,
// one line each, or "" for a file libPRADA reads.

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace nidplan::testing {

namespace prada_checks {

struct TextLiteral {
  bool negated = false;
  std::vector<std::string> args;
};

inline std::vector<TextLiteral> literalsOf(const std::string& line) {
  static const std::regex lit(R"((-?)([a-z][A-Za-z0-9_]*)\(([^)]*)\))");
  std::vector<TextLiteral> out;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), lit); it != std::sregex_iterator();
       ++it) {
    TextLiteral l;
    l.negated = (*it)[1].length() > 0;
    std::string args = (*it)[3];
    for (char& c : args)
      if (c == ',')
        c = ' ';
    std::istringstream in(args);
    for (std::string a; in >> a;)
      l.args.push_back(a);
    out.push_back(l);
  }
  return out;
}

inline bool isVariable(const std::string& a) {
  return !a.empty() && std::isupper(static_cast<unsigned char>(a[0]));
}

// an object libPRADA can name: a number of 10 or more (smaller numbers are its variables)
inline bool isObjectNumber(const std::string& a) {
  return !a.empty() && a.find_first_not_of("0123456789") == std::string::npos && std::stol(a) >= 10;
}

inline std::string withoutComment(const std::string& line) {
  return line.substr(0, line.find('#'));
}

}  // namespace prada_checks

/// A rules file: in each rule the variables are X Y Z V W U, the first new one X, the next
/// Y, and so on (first appearance: action, context, outcomes); in each context no positive
/// literal follows a negated one; with `numbered`, every constant is an object number.
inline std::string pradaRulesProblems(const std::string& text, bool numbered) {
  using namespace prada_checks;
  static const std::vector<std::string> names = {"X", "Y", "Z", "V", "W", "U"};
  std::string problems;
  std::vector<std::string> seen;  // the rule's variables in order of first appearance
  std::string section;
  bool negated_seen = false;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    line = withoutComment(line);
    const std::string where = "line " + std::to_string(number) + ": ";
    if (line.find("ACTION:") != std::string::npos) {
      section = "action";
      seen.clear();
      negated_seen = false;
      continue;
    }
    if (line.find("CONTEXT:") != std::string::npos) {
      section = "context";
      continue;
    }
    if (line.find("OUTCOMES:") != std::string::npos) {
      section = "outcomes";
      continue;
    }
    for (const TextLiteral& l : literalsOf(line)) {
      if (section == "context") {
        if (l.negated)
          negated_seen = true;
        else if (negated_seen)
          problems += where + "a positive context literal after a negated one\n";
      }
      for (const std::string& a : l.args) {
        if (isVariable(a)) {
          if (std::find(seen.begin(), seen.end(), a) == seen.end()) {
            if (seen.size() >= names.size() || names[seen.size()] != a)
              problems += where + "variable " + a + " where libPRADA's next is " +
                          (seen.size() < names.size() ? names[seen.size()] : "none") + "\n";
            seen.push_back(a);
          }
        } else if (numbered && !isObjectNumber(a)) {
          problems += where + "object '" + a + "' is not a number\n";
        }
      }
    }
  }
  return problems;
}

/// A state file as libPRADA's planning reads it: no object-list line, literals over object
/// numbers (with `numbered`).
inline std::string pradaStateProblems(const std::string& text, bool numbered) {
  using namespace prada_checks;
  std::string problems;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    line = withoutComment(line);
    const std::string where = "line " + std::to_string(number) + ": ";
    if (line.find('[') != std::string::npos)
      problems += where + "an object list\n";
    for (const TextLiteral& l : literalsOf(line))
      for (const std::string& a : l.args)
        if (isVariable(a) || (numbered && !isObjectNumber(a)))
          problems += where + "object '" + a + "' is not a number\n";
  }
  return problems;
}

}  // namespace nidplan::testing
