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
  std::optional<ObjectIndex> find(const std::string& name) const;
  const std::string& name(ObjectIndex i) const { return names_[i]; }
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, ObjectIndex> index_;
};

}  // namespace nidplan::relational
