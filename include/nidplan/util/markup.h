#pragma once
// Text put into XML, SVG or HTML.

#include <string>

namespace nidplan::util {

/// `text` with & < > " ' written as entities: safe in element text and in quoted attributes.
std::string escapeMarkup(const std::string& text);

}  // namespace nidplan::util
