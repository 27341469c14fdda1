#include "nidplan/util/line_lexer.h"

#include <gtest/gtest.h>

using namespace nidplan::util;

TEST(LineLexer, TokensAndColumns) {
  LineLexer lex("  0.8 on(X,Y) -inhand(61)  <noise> <-- # comment", SourceLocation{"f", 3, 0});
  std::vector<std::pair<std::string, int>> got;
  while (!lex.atEnd()) {
    const Token t = lex.next();
    got.push_back({t.text, t.column});
  }
  const std::vector<std::pair<std::string, int>> want = {
      {"0.8", 3}, {"on", 7},      {"(", 9},  {"X", 10},  {",", 11}, {"Y", 12},       {")", 13},
      {"-", 15},  {"inhand", 16}, {"(", 22}, {"61", 23}, {")", 25}, {"<noise>", 28}, {"<--", 36}};
  EXPECT_EQ(got, want);
}

TEST(LineLexer, NumbersWithExponentAndComparisons) {
  LineLexer lex("f(X)>=2 g()<=1e-3 h()+=4", SourceLocation{"f", 1, 0});
  std::vector<std::string> got;
  while (!lex.atEnd())
    got.push_back(lex.next().text);
  EXPECT_EQ(got, (std::vector<std::string>{"f", "(", "X", ")", ">=", "2", "g", "(", ")",
                                           "<=", "1e-3", "h", "(", ")", "+=", "4"}));
}

TEST(LineLexer, ErrorsCarryFileLineColumn) {
  try {
    LineLexer lex("on(X) $", SourceLocation{"rules.dat", 12, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "rules.dat:12:7: unexpected character '$'");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_EQ(e.where().column, 7);
  }
  LineLexer lex("grab X", SourceLocation{"r", 2, 0});
  lex.next();
  try {
    lex.expect("(", "'('");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "r:2:6: expected '(', found 'X'");
  }
}
