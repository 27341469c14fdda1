// Experience data: an object list, then (comment, state, action, state) per triple.

#include "nidplan/relational/io/experience_file.h"

#include "nidplan/relational/io/prada_files.h"
#include "nidplan/relational/io/read_limits.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

std::string writeExperiences(const std::vector<Experience>& experiences, const SymbolTable& symbols,
                             const ObjectTable& objects) {
  std::string out = "[";
  for (std::size_t i = 0; i < objects.size(); ++i)
    out += (i ? " " : "") + objects.name(static_cast<ObjectIndex>(i));
  out += "]\n";
  for (const Experience& e : experiences) {
    std::string comment = e.comment;
    for (char& c : comment)
      if (c == '\n' || c == '\r')
        c = ' ';
    out += "# " + comment + "\n";
    out += writeStateLiterals(e.before, symbols, objects) + "\n";
    out += toString(e.action, symbols, objects) + "\n";
    out += writeStateLiterals(e.after, symbols, objects) + "\n";
  }
  return out;
}

std::vector<Experience> readExperiences(const std::string& text, const std::string& file,
                                        const SymbolTable& symbols, ObjectTable& objects,
                                        std::size_t max_transitions) {
  int number = 0;
  std::vector<Experience> out;
  Experience current;
  int part = 0;  // 0: the state before, 1: the action, 2: the state after
  bool listed = false;
  for (const std::string& line : util::textLines(text)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos)
      continue;
    util::LineLexer lex(line, util::SourceLocation{file, number, 0});
    if (line[first] == '#') {
      if (part != 0)
        lex.fail("a comment in the middle of a triple (state, action, next state)");
      current.comment = line.substr(first + 1);
      current.comment.erase(0, current.comment.find_first_not_of(' '));
      continue;
    }
    if (lex.peek().is("[")) {
      if (listed || !out.empty() || part != 0)
        lex.fail("the object list comes once, before the experiences");
      readState(line, file, symbols, objects, NewObjects::Add, number);
      listed = true;
      continue;
    }
    if (part == 0 && out.size() >= max_transitions)
      lex.fail(
          beyondBoundMessage(max_transitions, "transitions", "relational::io::kMaxTransitions"));
    const NewObjects policy = listed ? NewObjects::Reject : NewObjects::Add;
    if (part == 1) {
      LiteralSyntax syn{symbols, objects, policy == NewObjects::Add, nullptr};
      current.action = parseActionLine(lex, syn);
    } else {
      State s = readState(line, file, symbols, objects, policy, number);
      (part == 0 ? current.before : current.after) = std::move(s);
    }
    if (++part == 3) {
      out.push_back(std::move(current));
      current = Experience{};
      part = 0;
    }
  }
  if (part != 0)
    throw util::InputError(util::SourceLocation{file, number, 0},
                           "the last experience is cut short: a triple is a state, an action "
                           "and the next state, a line each");
  // objects named after a state was read enlarge the states read before them
  for (Experience& e : out)
    for (State* s : {&e.before, &e.after}) {
      s->setObjectCount(objects.size());
      s->derive(symbols);
    }
  return out;
}

}  // namespace nidplan::relational::io
