#pragma once
// Errors that carry the place in an input file they are about.

#include <stdexcept>
#include <string>

namespace nidplan::util {

/// A place in a text file: 1-based line and column (0 means "whole line" / "whole file").
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "FILE:LINE:COL", "FILE:LINE" or "FILE", as much as is known.
  std::string str() const;
};

/// Bad input: a malformed or inconsistent file, a bad option. `what()` reads
/// "FILE:LINE:COL: message", the form compilers use, so editors can jump to it.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  explicit InputError(const std::string& message);  // not tied to a file

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A file that cannot be read or written (missing, permissions, disk full).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nidplan::util
