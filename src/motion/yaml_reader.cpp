#include "yaml_reader.h"

#include "nidplan/util/atomic_file.h"

namespace nidplan::motion {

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
  return root;
}

}  // namespace nidplan::motion
