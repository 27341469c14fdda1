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
  // bytes a terminal would not show are given by their code
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {"\xEF\xBB\xBFon(X)",
            "r:1:1: unexpected character byte 0xEF (a UTF-8 byte order mark: save the file "
            "without it)"},
           {std::string("on(X) \0", 7), "r:1:7: unexpected character byte 0x00"},
           {"on(X) \xEF\xBB\xBF", "r:1:7: unexpected character byte 0xEF"},  // not at the start
           {"\xEF(X)", "r:1:1: unexpected character byte 0xEF"}}) {
    try {
      LineLexer bad(text, SourceLocation{"r", 1, 0});
      FAIL() << "no error for " << says;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), says);
    }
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

TEST(LineLexer, TextLinesEndAtEveryKindOfLineEnd) {
  // Unix, Windows and old Mac ends mixed: each ends one line, so line numbers agree with editors
  EXPECT_EQ(textLines("a\nb\r\nc\rd"), (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(textLines("a\r\rb\n"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(textLines(""), std::vector<std::string>{});
  EXPECT_EQ(textLines("\n"), std::vector<std::string>{""});
}

TEST(LineLexer, NumbersBeyondDoubleAreRefused) {
  LineLexer lex("x=1e999", SourceLocation{"s", 4, 0});
  lex.next();
  lex.next();
  try {
    lex.expectNumber("a value");
    FAIL() << "1e999 read as a number";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s:4:3: number '1e999' is out of range (not finite as a double)");
  }
  LineLexer ok("1e308", SourceLocation{"s", 1, 0});
  EXPECT_EQ(ok.expectNumber("a value"), 1e308);
}
