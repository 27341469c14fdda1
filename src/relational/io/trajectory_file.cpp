// libPRADA's trajectory form: `# t=k`, a state, its action, ... , the last state.

#include "nidplan/relational/io/trajectory_file.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>

#include "nidplan/relational/io/prada_files.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

namespace {

/// k of a `# t=k` comment (the text after '#'), or nothing for any other comment.
std::optional<long> timeOf(const std::string& comment) {
  std::size_t i = comment.find_first_not_of(" \t");
  if (i == std::string::npos || comment.compare(i, 2, "t=") != 0)
    return std::nullopt;
  i += 2;
  const std::size_t digits = i;
  while (i < comment.size() && std::isdigit(static_cast<unsigned char>(comment[i])))
    ++i;
  if (i == digits || i - digits > 9 || comment.find_first_not_of(" \t\r", i) != std::string::npos)
    return std::nullopt;
  return std::stol(comment.substr(digits, i - digits));
}

}  // namespace

std::vector<Experience> readTrajectory(const std::string& text, const std::string& file,
                                       const SymbolTable& symbols, ObjectTable& objects,
                                       std::size_t max_transitions) {
  std::vector<State> states;
  std::vector<GroundAction> actions;
  long zero_time = -1;     // k of the first state, from the first `# t=k` (-1: none yet)
  long pending_time = -1;  // a `# t=k` waiting for its state
  int number = 0;
  int last_line = 0;  // of the last state or action, for the message of a cut-short end
  for (const std::string& line : util::textLines(text)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos)
      continue;
    util::LineLexer lex(line, util::SourceLocation{file, number, 0});
    const bool state_next = states.size() == actions.size();
    if (line[first] == '#') {
      const std::optional<long> t = timeOf(line.substr(first + 1));
      if (!t)
        continue;  // any other comment
      if (!state_next)
        lex.fail(
            "a time comment where the action of the state before it belongs (each state "
            "is followed by its action, only the last has none)");
      const long index = static_cast<long>(states.size());
      if (zero_time < 0)
        zero_time = *t - index;
      if (*t != zero_time + index)
        lex.fail("the times count the states up by one: state " + std::to_string(index + 1) +
                 " has t=" + std::to_string(zero_time + index) + ", found t=" + std::to_string(*t));
      pending_time = *t;
      continue;
    }
    if (line[first] == '[')
      lex.fail(
          "a trajectory has no object list (its objects are the ones its literals name); "
          "an object list starts nidplan's experience file: learn --format experience");
    last_line = number;
    if (state_next) {
      states.push_back(readState(line, file, symbols, objects, NewObjects::Add, number));
      pending_time = -1;
    } else {
      if (actions.size() >= max_transitions)
        lex.fail(
            beyondBoundMessage(max_transitions, "transitions", "relational::io::kMaxTransitions"));
      LiteralSyntax syn{symbols, objects, true, nullptr};
      actions.push_back(parseActionLine(lex, syn));
    }
  }
  if (pending_time >= 0)
    throw util::InputError(util::SourceLocation{file, number, 0},
                           "the trajectory ends with a time comment, without its state");
  if (!states.empty() && actions.size() == states.size())
    throw util::InputError(util::SourceLocation{file, last_line, 0},
                           "the trajectory ends with an action: the state it led to is missing "
                           "(the last state is the only one without an action)");
  // objects first named in a later state enlarge the states read before them
  for (State& s : states) {
    s.setObjectCount(objects.size());
    s.derive(symbols);
  }
  std::vector<Experience> out;
  for (std::size_t k = 0; k < actions.size(); ++k)
    out.push_back(
        Experience{states[k], actions[k], states[k + 1],
                   "t=" + std::to_string(std::max(zero_time, 0L) + static_cast<long>(k))});
  return out;
}

std::string writeTrajectory(const std::vector<Experience>& steps, const SymbolTable& symbols,
                            const ObjectTable& objects) {
  std::string out;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (k > 0 && !(steps[k].before == steps[k - 1].after))
      throw std::invalid_argument("writeTrajectory: step " + std::to_string(k + 1) +
                                  " does not start where step " + std::to_string(k) + " ended");
    out += "# t=" + std::to_string(k) + "\n" + writePradaState(steps[k].before, symbols, objects) +
           toString(steps[k].action, symbols, objects) + "\n";
  }
  if (!steps.empty())
    out += "# t=" + std::to_string(steps.size()) + "\n" +
           writePradaState(steps.back().after, symbols, objects);
  return out;
}

LearningDataForm detectLearningDataForm(const std::string& text) {
  for (const std::string& line : util::textLines(text)) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos)
      continue;
    if (line[first] != '#')
      return LearningDataForm::Experience;
    if (timeOf(line.substr(first + 1)))
      return LearningDataForm::Trajectory;
  }
  return LearningDataForm::Experience;
}

std::vector<Experience> readLearningData(const std::string& text, const std::string& file,
                                         const SymbolTable& symbols, ObjectTable& objects,
                                         const LearningDataForm* form,
                                         std::size_t max_transitions) {
  const LearningDataForm f = form ? *form : detectLearningDataForm(text);
  return f == LearningDataForm::Trajectory
             ? readTrajectory(text, file, symbols, objects, max_transitions)
             : readExperiences(text, file, symbols, objects, max_transitions);
}

}  // namespace nidplan::relational::io
