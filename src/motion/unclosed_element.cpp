#include "unclosed_element.h"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

namespace nidplan::motion::detail {

namespace {

// The end of the tag that starts at `open` ('<'): its '>', quotes respected; npos if none.
std::size_t tagEnd(const std::string& text, std::size_t open) {
  char quote = 0;
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote != 0) {
      if (text[i] == quote)
        quote = 0;
    } else if (text[i] == '"' || text[i] == '\'') {
      quote = text[i];
    } else if (text[i] == '>') {
      return i;
    }
  }
  return std::string::npos;
}

std::string nameAt(const std::string& text, std::size_t from) {
  std::size_t end = from;
  while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
         text[end] != '>' && text[end] != '/')
    ++end;
  return text.substr(from, end - from);
}

// Where a markup block that nests nothing and starts at `i` ends (past its closing text), or
// i if none starts there.
std::size_t skipNonElement(const std::string& text, std::size_t i) {
  for (const auto& [open, close] : {std::pair<std::string_view, std::string_view>{"<!--", "-->"},
                                    {"<![CDATA[", "]]>"},
                                    {"<?", "?>"},
                                    {"<!", ">"}}) {
    if (text.compare(i, open.size(), open) != 0)
      continue;
    const std::size_t end = text.find(close, i + open.size());
    return end == std::string::npos ? text.size() : end + close.size();
  }
  return i;
}

}  // namespace

std::optional<UnclosedElement> firstUnclosedElement(const std::string& text) {
  struct Open {
    std::string name;
    int line;
  };
  std::vector<Open> open;
  int line = 1;
  std::size_t i = 0;
  auto advance = [&](std::size_t to) {
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                        text.begin() + static_cast<std::ptrdiff_t>(to), '\n'));
    i = to;
  };
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string::npos)
      break;
    advance(lt);
    const std::size_t skipped = skipNonElement(text, i);
    if (skipped != i) {
      advance(skipped);
      continue;
    }
    const std::size_t gt = tagEnd(text, i);
    if (gt == std::string::npos)
      break;  // a tag the text ends in: what is open is still open
    if (i + 1 < text.size() && text[i + 1] == '/') {
      const std::string name = nameAt(text, i + 2);
      if (open.empty() || open.back().name != name)
        return open.empty() ? std::nullopt
                            : std::optional<UnclosedElement>(
                                  {open.back().name, open.back().line, name, line});
      open.pop_back();
    } else if (text[gt - 1] != '/') {
      open.push_back({nameAt(text, i + 1), line});
    }
    advance(gt + 1);
  }
  if (open.empty())
    return std::nullopt;
  advance(text.size());
  const int last = line - (!text.empty() && text.back() == '\n' ? 1 : 0);
  return UnclosedElement{open.back().name, open.back().line, "", std::max(1, last)};
}

}  // namespace nidplan::motion::detail
