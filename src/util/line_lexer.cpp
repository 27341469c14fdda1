#include "nidplan/util/line_lexer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace nidplan::util {

namespace {

// A byte as a reader can see it: printable ones quoted, others (a NUL, a control character, a
// byte of UTF-8) by their code.
std::string shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f)
    return std::string("'") + c + "'";
  char code[16];
  std::snprintf(code, sizeof code, "byte 0x%02X", u);
  return code;
}

}  // namespace

namespace {

bool wordStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool wordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

}  // namespace

LineLexer::LineLexer(std::string_view line, SourceLocation where) : where_(std::move(where)) {
  std::size_t i = 0;
  const std::size_t n = line.size();
  auto push = [&](Token::Kind k, std::size_t begin, std::size_t end) {
    tokens_.push_back(
        {k, std::string(line.substr(begin, end - begin)), static_cast<int>(begin) + 1});
  };
  while (i < n) {
    const char c = line[i];
    if (c == '#')
      break;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    if (wordStart(c)) {
      while (i < n && wordChar(line[i]))
        ++i;
      push(Token::Kind::Word, begin, i);
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(line[i + 1])))) {
      while (i < n && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.'))
        ++i;
      if (i < n && (line[i] == 'e' || line[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < n && (line[j] == '+' || line[j] == '-'))
          ++j;
        if (j < n && std::isdigit(static_cast<unsigned char>(line[j]))) {
          i = j;
          while (i < n && std::isdigit(static_cast<unsigned char>(line[i])))
            ++i;
        }
      }
      push(Token::Kind::Number, begin, i);
    } else {
      auto starts = [&](std::string_view s) { return line.substr(i, s.size()) == s; };
      std::size_t len = 1;
      for (std::string_view s : {"<no-change>", "<noise>", "<--", "<=", ">=", "+="}) {
        if (starts(s)) {
          len = s.size();
          break;
        }
      }
      if (len == 1 && std::string_view("()[],=<>+-*/?:").find(c) == std::string_view::npos) {
        tokens_.push_back({Token::Kind::Punct, std::string(1, c), static_cast<int>(begin) + 1});
        // a byte order mark stands at the start of the first line
        failAt(tokens_.back(), "unexpected character " + shown(c) +
                                   (begin == 0 && line.substr(0, 3) == "\xEF\xBB\xBF"
                                        ? " (a UTF-8 byte order mark: save the file without it)"
                                        : ""));
      }
      i += len;
      push(Token::Kind::Punct, begin, i);
    }
  }
  tokens_.push_back({Token::Kind::End, "", static_cast<int>(n) + 1});
}

const Token& LineLexer::peek(std::size_t ahead) const {
  const std::size_t p = pos_ + ahead;
  return p < tokens_.size() ? tokens_[p] : tokens_.back();
}

Token LineLexer::next() {
  Token t = tokens_[pos_];
  if (t.kind != Token::Kind::End)
    ++pos_;
  return t;
}

bool LineLexer::accept(std::string_view punct) {
  if (peek().is(punct)) {
    ++pos_;
    return true;
  }
  return false;
}

void LineLexer::expect(std::string_view punct, std::string_view what) {
  if (!accept(punct))
    fail("expected " + std::string(what) + ", found " + describe(peek()));
}

std::string LineLexer::expectWord(std::string_view what) {
  if (peek().kind != Token::Kind::Word)
    fail("expected " + std::string(what) + ", found " + describe(peek()));
  return next().text;
}

double LineLexer::expectNumber(std::string_view what) {
  const Token start = peek();
  const bool negative = accept("-");
  if (peek().kind != Token::Kind::Number)
    failAt(start, "expected " + std::string(what) + ", found " + describe(start));
  const Token t = next();
  char* end = nullptr;
  const double v = std::strtod(t.text.c_str(), &end);
  if (end == nullptr || *end != '\0')
    failAt(t, "malformed number '" + t.text + "'");
  if (!std::isfinite(v))
    failAt(t, "number '" + t.text + "' is out of range (not finite as a double)");
  return negative ? -v : v;
}

SourceLocation LineLexer::here() const {
  SourceLocation w = where_;
  w.column = peek().column;
  return w;
}

void LineLexer::fail(const std::string& message) const {
  throw InputError(here(), message);
}

void LineLexer::failAt(const Token& t, const std::string& message) const {
  SourceLocation w = where_;
  w.column = t.column;
  throw InputError(w, message);
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::Kind::End:
      return "end of line";
    case Token::Kind::Number:
      return "number '" + t.text + "'";
    case Token::Kind::Word:
      return "'" + t.text + "'";
    case Token::Kind::Punct:
      return "'" + t.text + "'";
  }
  return "?";
}

std::vector<std::string> textLines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r')
      continue;
    lines.emplace_back(text.substr(begin, i - begin));
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
      ++i;
    begin = i + 1;
  }
  if (begin < text.size())
    lines.emplace_back(text.substr(begin));  // the last line has no end
  return lines;
}

}  // namespace nidplan::util
