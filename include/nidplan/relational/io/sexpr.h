#pragma once
// S-expressions with their places in the file, for reading PDDL-family files.

#include <string>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::relational::io {

struct SExpr {
  bool list = false;
  std::string atom;  // lower-cased (PDDL is case-insensitive); empty for lists
  std::vector<SExpr> items;
  int line = 0, column = 0;

  bool isAtom() const { return !list; }
  bool isAtom(const char* text) const { return !list && atom == text; }
  /// The first item's text, "" if this is not a list starting with an atom.
  const std::string& head() const;
  std::size_t size() const { return items.size(); }
  const SExpr& operator[](std::size_t i) const { return items[i]; }
};

/// Every top-level expression of `text`; `;` starts a comment. InputError (FILE:LINE:COL) on an
/// unclosed or unopened parenthesis.
std::vector<SExpr> readSExprs(const std::string& text, const std::string& file);

/// A location for messages about `e`.
inline util::SourceLocation at(const std::string& file, const SExpr& e) {
  return {file, e.line, e.column};
}

}  // namespace nidplan::relational::io
