#include "yaml_reader.h"

#include <set>

#include "nidplan/util/atomic_file.h"

namespace nidplan::motion {

namespace {

// Our files nest a few levels and hold a few hundred nodes. A recursive alias (&a [*a]) nests
// without end, and aliases of aliases multiply (ten of ten of ten ...: a file of a few hundred
// bytes that reads as billions of nodes): a reader that followed either would never return.
constexpr int kMaxDepth = 64;
constexpr long kMaxNodes = 1000000;

void refuseDuplicateKeys(const YAML::Node& n, const std::string& path, long& visited,
                         int depth = 0) {
  if (depth > kMaxDepth)
    throw util::InputError(
        util::SourceLocation{path, n.Mark().line + 1, n.Mark().column + 1},
        "nested more than " + std::to_string(kMaxDepth) + " deep (a recursive alias?)");
  if (++visited > kMaxNodes)
    throw util::InputError(util::SourceLocation{path, n.Mark().line + 1, n.Mark().column + 1},
                           "more than " + std::to_string(kMaxNodes) +
                               " values once aliases are expanded (aliases of aliases?)");
  if (n.IsSequence()) {
    for (const YAML::Node& x : n)
      refuseDuplicateKeys(x, path, visited, depth + 1);
  } else if (n.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : n) {
      if (kv.first.IsScalar() && !keys.insert(kv.first.Scalar()).second)
        throw util::InputError(
            util::SourceLocation{path, kv.first.Mark().line + 1, kv.first.Mark().column + 1},
            "'" + kv.first.Scalar() + "' is given twice in this map");
      refuseDuplicateKeys(kv.first, path, visited, depth + 1);
      refuseDuplicateKeys(kv.second, path, visited, depth + 1);
    }
  }
}

}  // namespace

YAML::Node loadYamlMap(const std::string& path, const std::string& what) {
  return parseYamlMap(util::readFile(path), path, what);
}

YAML::Node parseYamlMap(const std::string& text, const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw util::InputError(util::SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw util::InputError(util::SourceLocation{path, 1, 1}, what + " must be a YAML map");
  long visited = 0;
  refuseDuplicateKeys(root, path, visited);
  return root;
}

}  // namespace nidplan::motion
