#include "nidplan/ippc/xml.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "nidplan/util/markup.h"

namespace nidplan::ippc::xml {

namespace {

constexpr int kMaxDepth = 64;  // the protocol nests 5 deep; deeper is an attack or a bug

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isNameStart(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || u == '_' || u == ':' || u >= 0x80;
}
bool isNameChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return isNameStart(c) || (u >= '0' && u <= '9') || u == '-' || u == '.';
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Thrown in stream mode when the text ends inside an element: wait for more bytes.
struct Incomplete {};

class Parser {
 public:
  Parser(const std::string& text, const std::string& source, bool stream, int base_line,
         int base_column)
      : text_(text),
        source_(source),
        stream_(stream),
        base_line_(base_line),
        base_column_(base_column) {}

  std::size_t pos = 0;

  /// Skips white space, comments and processing instructions outside elements. Stops at the
  /// end of the text or at the '<' of an element.
  void skipMisc() {
    while (true) {
      while (pos < text_.size() && isSpace(text_[pos]))
        ++pos;
      if (pos >= text_.size())
        return;
      if (text_[pos] != '<')
        fail(pos, "text outside an element");
      if (startsWith("<?")) {
        skipPast("<?", "?>", "processing instruction");
      } else if (startsWith("<!--")) {
        skipPast("<!--", "-->", "comment");
      } else if (startsWith("<!")) {
        fail(pos, "DTDs and CDATA sections are not supported");
      } else {
        return;
      }
    }
  }

  Element element(int depth) {
    const std::size_t open = pos;
    expect('<');
    Element e;
    e.name = name("element name");
    // attributes
    while (true) {
      const bool spaced = skipSpace();
      const char c = peek();
      if (c == '/') {
        ++pos;
        expect('>');
        return e;
      }
      if (c == '>') {
        ++pos;
        break;
      }
      if (!spaced)
        fail(pos, "expected white space, '>' or '/>' in <" + e.name + ">");
      std::string key = name("attribute name");
      skipSpace();
      expect('=');
      skipSpace();
      std::string value = attributeValue();
      if (e.attribute(key) != nullptr)
        fail(pos, "attribute '" + key + "' repeated in <" + e.name + ">");
      e.attributes.emplace_back(std::move(key), std::move(value));
    }
    // content
    while (true) {
      const char c = peek();
      if (c == '&') {
        reference(e.text);
      } else if (c != '<') {
        e.text += c;
        ++pos;
      } else if (startsWith("</")) {
        const std::size_t at = pos;
        pos += 2;
        const std::string closing = name("closing tag name");
        skipSpace();
        expect('>');
        if (closing != e.name)
          fail(at, "expected </" + e.name + "> (opened at " + where(open) + "), found </" +
                       closing + ">");
        return e;
      } else if (startsWith("<!--")) {
        skipPast("<!--", "-->", "comment");
      } else if (startsWith("<?")) {
        skipPast("<?", "?>", "processing instruction");
      } else if (startsWith("<!")) {
        fail(pos, "DTDs and CDATA sections are not supported");
      } else {
        if (depth + 1 >= kMaxDepth)
          fail(pos, "elements nested more than " + std::to_string(kMaxDepth) + " deep");
        e.children.push_back(element(depth + 1));
      }
    }
  }

  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    util::SourceLocation loc;
    loc.file = source_;
    locate(at, loc.line, loc.column);
    throw util::InputError(loc, "malformed XML: " + message);
  }

 private:
  char peek(std::size_t k = 0) const {
    if (pos + k >= text_.size()) {
      if (stream_)
        throw Incomplete{};
      fail(text_.size(), "unexpected end of the text");
    }
    return text_[pos + k];
  }
  bool startsWith(const char* s) const {
    for (std::size_t k = 0; s[k] != '\0'; ++k)
      if (peek(k) != s[k])
        return false;
    return true;
  }
  void expect(char c) {
    if (peek() != c)
      fail(pos, std::string("expected '") + c + "', found '" + text_[pos] + "'");
    ++pos;
  }
  bool skipSpace() {
    const std::size_t start = pos;
    while (isSpace(peek()))
      ++pos;
    return pos > start;
  }
  // From past `open` (at pos), which may not overlap `end`: "<!-->" opens a comment, it does
  // not close one (as the stream reader scans it).
  void skipPast(const char* open, const char* end, const char* what) {
    const std::size_t found = text_.find(end, pos + std::strlen(open));
    if (found == std::string::npos) {
      if (stream_)
        throw Incomplete{};
      fail(pos, std::string("unterminated ") + what);
    }
    pos = found + std::strlen(end);
  }
  std::string name(const char* what) {
    if (!isNameStart(peek()))
      fail(pos, std::string("expected an ") + what + ", found '" + text_[pos] + "'");
    std::string n;
    while (isNameChar(peek()))
      n += text_[pos++];
    return n;
  }
  std::string attributeValue() {
    const char quote = peek();
    if (quote != '"' && quote != '\'')
      fail(pos, "expected a quoted attribute value");
    ++pos;
    std::string v;
    while (true) {
      const char c = peek();
      if (c == quote) {
        ++pos;
        return v;
      }
      if (c == '<')
        fail(pos, "'<' in an attribute value");
      if (c == '&') {
        reference(v);
      } else {
        v += c;
        ++pos;
      }
    }
  }
  void reference(std::string& out) {
    const std::size_t at = pos;
    ++pos;  // '&'
    std::string ref;
    while (peek() != ';') {
      if (ref.size() > 10 || isSpace(text_[pos]) || text_[pos] == '<' || text_[pos] == '&')
        fail(at, "'&' that does not start an entity (write &amp;)");
      ref += text_[pos++];
    }
    ++pos;  // ';'
    if (ref == "lt") {
      out += '<';
    } else if (ref == "gt") {
      out += '>';
    } else if (ref == "amp") {
      out += '&';
    } else if (ref == "quot") {
      out += '"';
    } else if (ref == "apos") {
      out += '\'';
    } else if (ref.size() >= 2 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string digits = ref.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      bool ok = !digits.empty();
      for (char d : digits) {
        int v = -1;
        if (d >= '0' && d <= '9')
          v = d - '0';
        else if (hex && d >= 'a' && d <= 'f')
          v = d - 'a' + 10;
        else if (hex && d >= 'A' && d <= 'F')
          v = d - 'A' + 10;
        if (v < 0 || cp > 0x10FFFF) {
          ok = false;
          break;
        }
        cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(v);
      }
      if (!ok || cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        fail(at, "bad character reference &" + ref + ";");
      appendUtf8(out, cp);
    } else {
      fail(at, "unknown entity &" + ref + ";");
    }
  }
  void locate(std::size_t at, int& line, int& column) const {
    int newlines = 0;
    std::size_t line_start = std::string::npos;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i)
      if (text_[i] == '\n') {
        ++newlines;
        line_start = i + 1;
      }
    line = base_line_ + newlines + 1;
    column =
        static_cast<int>(line_start == std::string::npos ? base_column_ + at : at - line_start) + 1;
  }
  std::string where(std::size_t at) const {
    int line = 0, column = 0;
    locate(at, line, column);
    return std::to_string(line) + ":" + std::to_string(column);
  }

  const std::string& text_;
  const std::string& source_;
  bool stream_;
  int base_line_;
  int base_column_;
};

void writeTo(std::string& out, const Element& e) {
  out += '<';
  out += e.name;
  for (const auto& [k, v] : e.attributes) {
    out += ' ';
    out += k;
    out += "=\"";
    out += escape(v);
    out += '"';
  }
  if (e.text.empty() && e.children.empty()) {
    out += "/>";
    return;
  }
  out += '>';
  out += escape(e.text);
  for (const Element& c : e.children)
    writeTo(out, c);
  out += "</";
  out += e.name;
  out += '>';
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b]))
    ++b;
  while (e > b && isSpace(s[e - 1]))
    --e;
  return s.substr(b, e - b);
}

}  // namespace

Element& Element::add(Element e) {
  children.push_back(std::move(e));
  return children.back();
}

Element& Element::add(const std::string& child_name, const std::string& child_text) {
  return add(Element(child_name, child_text));
}

const Element* Element::child(const std::string& child_name) const {
  for (const Element& c : children)
    if (c.name == child_name)
      return &c;
  return nullptr;
}

std::string Element::childText(const std::string& child_name) const {
  const Element* c = child(child_name);
  if (c == nullptr)
    throw util::InputError("<" + name + "> has no <" + child_name + ">");
  return c->trimmedText();
}

std::string Element::trimmedText() const {
  return trim(text);
}

const std::string* Element::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key)
      return &v;
  return nullptr;
}

bool Element::operator==(const Element& o) const {
  return name == o.name && attributes == o.attributes && text == o.text && children == o.children;
}

std::string escape(const std::string& text) {
  return util::escapeMarkup(text);
}

std::string write(const Element& e) {
  std::string out;
  writeTo(out, e);
  return out;
}

Element parse(const std::string& text, const std::string& source) {
  Parser p(text, source, false, 0, 0);
  p.skipMisc();
  if (p.pos >= text.size())
    p.fail(p.pos, "no element");
  Element e = p.element(0);
  p.skipMisc();
  if (p.pos < text.size())
    p.fail(p.pos, "a second top-level element");
  return e;
}

StreamReader::StreamReader(std::string source, std::size_t max_bytes, std::size_t parse_every_piece)
    : source_(std::move(source)), max_bytes_(max_bytes), parse_every_piece_(parse_every_piece) {}

void StreamReader::feed(const char* data, std::size_t n) {
  buffer_.append(data, n);
}

namespace {

enum ScanState { kText, kMarkup, kBang, kTag, kEndTag, kQuoted1, kQuoted2, kComment, kInstruction };

// Advances `scan` over `text` until a top-level element ends or the text ends. It only
// decides when the parser is worth calling: at the end of an element, and at anything the
// parser may refuse outside one (text, DTDs), so that an error is not held back. The parser
// stays the judge of every byte.
void scanForElementEnd(const std::string& text, detail::ElementScan& scan) {
  auto closeElement = [&scan](std::size_t at) {
    scan.offset = at + 1;
    scan.state = kText;
    if (--scan.depth <= 0)
      scan.ready = true;
  };
  for (std::size_t i = scan.offset; i < text.size() && !scan.ready; ++i) {
    const char c = text[i];
    switch (scan.state) {
      case kText:
        if (c == '<')
          scan.state = kMarkup;
        else if (scan.depth == 0 && !isSpace(c))
          scan.ready = true;  // text outside an element: the parser's error
        break;
      case kMarkup:
        scan.slash = false;
        scan.matched = 0;
        scan.state = c == '/' ? kEndTag : c == '!' ? kBang : c == '?' ? kInstruction : kTag;
        if (scan.state == kTag && !isNameStart(c))
          scan.ready = true;  // "<" and no name: the parser's error
        else if (scan.state == kTag)
          ++scan.depth;
        break;
      case kBang:  // "<!": a comment if "--" follows, else something the parser refuses
        if (c != '-') {
          scan.ready = true;
        } else if (++scan.matched == 2) {
          scan.state = kComment;
          scan.matched = 0;
        }
        break;
      case kComment:  // until "-->"
        scan.matched = c == '-'                          ? std::min(scan.matched + 1, 2)
                       : (c == '>' && scan.matched == 2) ? 3
                                                         : 0;
        if (scan.matched == 3)
          scan.state = kText;
        break;
      case kInstruction:  // until "?>"
        if (c == '>' && scan.matched == 1)
          scan.state = kText;
        scan.matched = c == '?' ? 1 : 0;
        break;
      case kTag:
        if (c == '<') {
          scan.ready = true;  // '<' inside a tag: the parser's error
        } else if (c == '"' || c == '\'') {
          scan.state = c == '"' ? kQuoted2 : kQuoted1;
        } else if (c == '>') {
          if (scan.slash)
            closeElement(i);  // <name .../>
          else
            scan.state = kText;
        }
        scan.slash = c == '/';
        break;
      case kQuoted1:
      case kQuoted2:
        if (c == (scan.state == kQuoted2 ? '"' : '\''))
          scan.state = kTag;
        else if (c == '<')
          scan.ready = true;  // '<' in an attribute value: the parser's error
        break;
      case kEndTag:
        if (c == '>')
          closeElement(i);
        break;
    }
    if (!scan.ready)
      scan.offset = i + 1;
  }
}

}  // namespace

bool StreamReader::worthParsing() {
  if (buffer_.size() <= parse_every_piece_)
    return true;
  scanForElementEnd(buffer_, scan_);
  return scan_.ready;
}

std::optional<Element> StreamReader::next() {
  if (!worthParsing()) {
    if (buffer_.size() > max_bytes_)
      throw util::InputError(util::SourceLocation{source_, consumed_lines_ + 1, 0},
                             "a message longer than " + std::to_string(max_bytes_) + " bytes");
    return std::nullopt;
  }
  ++parses_;
  Parser p(buffer_, source_, true, consumed_lines_, consumed_column_);
  std::optional<Element> out;
  try {
    p.skipMisc();
    if (p.pos < buffer_.size())
      out = p.element(0);
  } catch (const Incomplete&) {
    if (buffer_.size() > max_bytes_)
      throw util::InputError(util::SourceLocation{source_, consumed_lines_ + 1, 0},
                             "a message longer than " + std::to_string(max_bytes_) + " bytes");
    // the scan and the parser disagree (bytes the parser will refuse once it sees more):
    // scan on, and parse again at the next end
    scan_.ready = false;
    return std::nullopt;
  }
  // drop what was read, keeping track of the position in the stream
  for (std::size_t i = 0; i < p.pos; ++i) {
    if (buffer_[i] == '\n') {
      ++consumed_lines_;
      consumed_column_ = 0;
    } else {
      ++consumed_column_;
    }
  }
  buffer_.erase(0, p.pos);
  scan_ = detail::ElementScan{};
  return out;
}

bool StreamReader::hasPartial() const {
  for (char c : buffer_)
    if (!isSpace(c))
      return true;
  return false;
}

}  // namespace nidplan::ippc::xml
