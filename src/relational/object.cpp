#include "nidplan/relational/object.h"

#include "nidplan/util/error.h"

namespace nidplan::relational {

ObjectIndex ObjectTable::intern(const std::string& name) {
  auto it = index_.find(name);
  if (it != index_.end())
    return it->second;
  if (names_.size() >= static_cast<std::size_t>(kMaxObjects - 1))
    throw util::InputError("too many objects (at most " + std::to_string(kMaxObjects - 1) + ")");
  const auto i = static_cast<ObjectIndex>(names_.size());
  names_.push_back(name);
  index_.emplace(name, i);
  return i;
}

std::optional<ObjectIndex> ObjectTable::find(const std::string& name) const {
  if (auto n = numbers_.find(name); n != numbers_.end())
    return n->second;
  auto it = index_.find(name);
  if (it == index_.end())
    return std::nullopt;
  return it->second;
}

void ObjectTable::addNumber(const std::string& number, ObjectIndex i) {
  numbers_[number] = i;
}

}  // namespace nidplan::relational
