#include "nidplan/relational/io/object_numbers.h"

#include <set>

#include "nidplan/util/line_lexer.h"
#include "prada_syntax.h"

namespace nidplan::relational::io {

using util::LineLexer;
using util::SourceLocation;
using util::Token;

ObjectTable numberedObjects(const ObjectTable& named) {
  ObjectTable numbered;
  for (std::size_t i = 0; i < named.size(); ++i)
    numbered.intern(std::to_string(kFirstObjectNumber + static_cast<int>(i)));
  return numbered;
}

std::string writeObjectNames(const ObjectTable& named) {
  std::string out =
      "# The objects, in order: the number the other files name each by, then its name.\n";
  for (std::size_t i = 0; i < named.size(); ++i)
    out += std::to_string(kFirstObjectNumber + static_cast<int>(i)) + " " +
           named.name(static_cast<ObjectIndex>(i)) + "\n";
  return out;
}

void readObjectNames(const std::string& text, const std::string& file, ObjectTable& objects) {
  std::set<std::string> numbers, names;
  int number = 0;
  for (const std::string& line : util::textLines(text)) {
    ++number;
    LineLexer lex(line, SourceLocation{file, number, 0});
    if (lex.atEnd())
      continue;
    const Token n = lex.peek();
    if (n.kind != Token::Kind::Number ||
        n.text.find_first_not_of("0123456789") != std::string::npos)
      lex.fail("expected an object's number (a whole number), found " + util::describe(n));
    lex.next();
    const Token name = lex.peek();
    if (name.kind != Token::Kind::Word && name.kind != Token::Kind::Number)
      lex.fail("expected the name of object " + n.text + ", found " + util::describe(name));
    if (name.kind == Token::Kind::Word && isVariableName(name.text))
      lex.failAt(name, "object names start with a lower-case letter or a digit");
    lex.next();
    if (!lex.atEnd())
      lex.fail("unexpected " + util::describe(lex.peek()) + " after the object's name");
    if (!numbers.insert(n.text).second)
      lex.failAt(n, "number " + n.text + " is given twice");
    if (!names.insert(name.text).second)
      lex.failAt(name, "object '" + name.text + "' is named twice");
    // by its name, not find(): an object named like another's number is still its own
    const ObjectIndex i = objects.intern(name.text);
    objects.addNumber(n.text, i);
  }
}

}  // namespace nidplan::relational::io
