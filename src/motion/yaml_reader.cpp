#include "yaml_reader.h"

#include <set>

#include "nidplan/util/atomic_file.h"

namespace nidplan::motion {

namespace {

// Our files nest a few levels; a recursive alias (&a [*a]) nests without end, and a reader
// that followed it would never return.
constexpr int kMaxDepth = 64;

void refuseDuplicateKeys(const YAML::Node& n, const std::string& path, int depth = 0) {
  if (depth > kMaxDepth)
    throw util::InputError(
        util::SourceLocation{path, n.Mark().line + 1, n.Mark().column + 1},
        "nested more than " + std::to_string(kMaxDepth) + " deep (a recursive alias?)");
  if (n.IsSequence()) {
    for (const YAML::Node& x : n)
      refuseDuplicateKeys(x, path, depth + 1);
  } else if (n.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : n) {
      if (kv.first.IsScalar() && !keys.insert(kv.first.Scalar()).second)
        throw util::InputError(
            util::SourceLocation{path, kv.first.Mark().line + 1, kv.first.Mark().column + 1},
            "'" + kv.first.Scalar() + "' is given twice in this map");
      refuseDuplicateKeys(kv.first, path, depth + 1);
      refuseDuplicateKeys(kv.second, path, depth + 1);
    }
  }
}

}  // namespace

YAML::Node loadYamlMap(const std::string& path, const std::string& what) {
  const std::string text = util::readFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw util::InputError(util::SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw util::InputError(util::SourceLocation{path, 1, 1}, what + " must be a YAML map");
  refuseDuplicateKeys(root, path);
  return root;
}

}  // namespace nidplan::motion
