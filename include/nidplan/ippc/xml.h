#pragma once
// The little XML the IPPC protocol needs: elements with attributes, character data, self-closing
// tags, the five named entities and numeric character references. Comments, processing
// instructions and an <?xml?> declaration are skipped; DTDs and CDATA are not supported.
// Strict: anything else malformed is a util::InputError.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::ippc::xml {

struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<Element> children;
  /// The element's own character data, entities decoded, pieces between children joined
  /// (the protocol never mixes text and child elements).
  std::string text;

  Element() = default;
  explicit Element(std::string n, std::string t = {}) : name(std::move(n)), text(std::move(t)) {}

  /// Appends a child and returns it, for building messages.
  Element& add(Element e);
  Element& add(const std::string& child_name, const std::string& child_text = {});

  /// The first child called `child_name`, or nullptr.
  const Element* child(const std::string& child_name) const;
  bool has(const std::string& child_name) const { return child(child_name) != nullptr; }
  /// The trimmed text of the first child called `child_name`; InputError naming `name` if absent.
  std::string childText(const std::string& child_name) const;
  /// text without leading and trailing white space.
  std::string trimmedText() const;
  /// The attribute's value, or nullptr.
  const std::string* attribute(const std::string& key) const;

  bool operator==(const Element& o) const;
  bool operator!=(const Element& o) const { return !(*this == o); }
};

/// Text with & < > " ' replaced by entities.
std::string escape(const std::string& text);
/// The element, compact: no white space is added anywhere (the server reads white space as
/// text). An element with no text and no children is written self-closing.
std::string write(const Element& e);

/// Parses a document holding exactly one element (white space, comments and processing
/// instructions around it allowed). `source` names the text in errors.
Element parse(const std::string& text, const std::string& source = "xml");

namespace detail {
/// Where a scan for the end of the first top-level element stands (xml.cpp): a large message
/// arriving in pieces is scanned once, byte by byte, and parsed when it is whole, instead of
/// parsed again from its start at every piece.
struct ElementScan {
  std::size_t offset = 0;  // bytes of the buffer scanned
  int state = 0;
  int depth = 0;       // elements open
  int matched = 0;     // characters of a delimiter ("-->", "?>") matched so far
  bool slash = false;  // the previous character of a tag was '/'
  bool ready = false;  // an element ends, or something the parser must judge, at `offset`
};
}  // namespace detail

/// An incremental reader for a stream of top-level elements, as they arrive from a socket:
/// bytes may come split anywhere, and several elements may come in one piece. Elements are
/// found by balancing tags, not by lines. A message of up to `parse_every_piece` bytes (64 KiB)
/// is parsed on every piece; a longer one once a scan of its bytes has seen its end, so that
/// reading it costs time linear in its length.
class StreamReader {
 public:
  /// `source` names the stream in errors ("HOST:PORT"); `max_bytes` bounds one element.
  explicit StreamReader(std::string source = "xml", std::size_t max_bytes = 16u << 20,
                        std::size_t parse_every_piece = 64u << 10);

  void feed(const char* data, std::size_t n);
  void feed(const std::string& data) { feed(data.data(), data.size()); }
  /// The next complete element, or nullopt until more bytes arrive. Throws InputError for
  /// malformed XML (at the line and column in the stream) or an element over max_bytes.
  std::optional<Element> next();
  /// Whether bytes other than white space are waiting (a partial element).
  bool hasPartial() const;
  /// How many times the buffer has been parsed so far (each call of next() that parsed).
  std::size_t parses() const { return parses_; }

 private:
  bool worthParsing();
  std::string source_;
  std::size_t max_bytes_;
  std::size_t parse_every_piece_;
  std::string buffer_;
  int consumed_lines_ = 0;   // lines before buffer_ starts, for messages
  int consumed_column_ = 0;  // column of buffer_'s first byte on its line, 0-based
  detail::ElementScan scan_;
  std::size_t parses_ = 0;
};

}  // namespace nidplan::ippc::xml
