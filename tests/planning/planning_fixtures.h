#pragma once
// Shared by the planning tests: loading the shipped domains and naming actions and atoms.

#include <string>
#include <vector>

#include "nidplan/planning/task.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"

namespace nidplan::testing {

inline relational::Domain loadProblem(const std::string& folder) {
  return relational::io::loadDomain(relational::io::DomainFiles::inFolder(folder));
}
inline std::string domainPath(const std::string& rel) {
  return std::string(NIDPLAN_SOURCE_DIR) + "/domains/" + rel;
}
inline std::string dataPath(const std::string& rel) {
  return std::string(NIDPLAN_TEST_DATA) + "/" + rel;
}

/// tests/data/ppddl/small_triangle_tireworld.pddl converted into NID rules, read once.
inline const relational::io::ConvertedProblem& smallTriangleTireworld() {
  static const relational::io::ConvertedProblem p = [] {
    auto [d, pr] =
        relational::io::ppddl::readPpddl(dataPath("ppddl/small_triangle_tireworld.pddl"), "");
    return relational::io::convertToNid(d, pr);
  }();
  return p;
}

/// tests/data/ppddl/small_blocksworld.pddl converted into NID rules, read once.
inline const relational::io::ConvertedProblem& smallBlocksworld() {
  static const relational::io::ConvertedProblem p = [] {
    auto [d, pr] = relational::io::ppddl::readPpddl(dataPath("ppddl/small_blocksworld.pddl"), "");
    return relational::io::convertToNid(d, pr);
  }();
  return p;
}

/// Index into task.actions() of the action written "name(arg ...)" with object names.
inline std::size_t actionIndex(const planning::PlanningTask& task, const std::string& text) {
  for (std::size_t i = 0; i < task.actions().size(); ++i)
    if (task.actionName(task.actions()[i]) == text)
      return i;
  throw std::runtime_error("no action " + text);
}

inline relational::GroundAtom atom(const relational::Domain& d, const std::string& sym,
                                   const std::vector<std::string>& args) {
  std::vector<relational::ObjectIndex> ids;
  for (const auto& a : args)
    ids.push_back(*d.objects.find(a));
  return relational::makeAtom(*d.symbols.find(sym), ids.data(), static_cast<int>(ids.size()));
}

}  // namespace nidplan::testing
