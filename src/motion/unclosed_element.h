#pragma once
// What tinyxml does not say when an element is left open: it stops at the close tag that does
// not match ("Error reading end tag" at a </robot>) or past the end of the text, and names
// neither the element left open nor where it opened. A scan of the tags finds it.

#include <optional>
#include <string>

namespace nidplan::motion::detail {

struct UnclosedElement {
  std::string name;    // the innermost element still open
  int line = 0;        // where it opens
  std::string found;   // the close tag met instead ("robot"); empty: the text ended
  int found_line = 0;  // the close tag's line, or the text's last line
};

/// The first element left open in `text`: at the first close tag that does not close the
/// innermost open element, or at the end of the text; nothing if every element is closed.
/// Comments, CDATA sections, declarations and processing instructions nest nothing, and a
/// '>' inside a quoted attribute value ends no tag.
std::optional<UnclosedElement> firstUnclosedElement(const std::string& text);

}  // namespace nidplan::motion::detail
