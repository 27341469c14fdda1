#pragma once
// The objects of a problem. libPRADA names objects by numbers (60, 61, ...); nidplan also
// accepts names (a, table). Either way an object is its name; inside, a dense index.

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "nidplan/relational/literal.h"

namespace nidplan::relational {

class ObjectTable {
 public:
  /// The index of `name`, adding it if new.
  ObjectIndex intern(const std::string& name);
  /// The object named `name`, or numbered `name` (a number comes first: see addNumber).
  std::optional<ObjectIndex> find(const std::string& name) const;
  /// Lets `number` name object `i` as well: a numbered file's name for it, which
  /// io/object_numbers.h reads from a problem's side file. A number given there wins over an
  /// object whose name happens to be that number, so the numbered files read consistently.
  void addNumber(const std::string& number, ObjectIndex i);
  const std::string& name(ObjectIndex i) const { return names_[i]; }
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, ObjectIndex> index_;
  std::unordered_map<std::string, ObjectIndex> numbers_;
};

}  // namespace nidplan::relational
