#include "nidplan/motion/primitive_writer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {

namespace fs = std::filesystem;

namespace {

/// The shortest text that reads back as exactly v.
std::string number(double v) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v)
      break;
  }
  return buf;
}

/// A top-level `key: old  # comment` line with `value` in place of `old`.
std::string withValue(const std::string& line, const std::string& value) {
  const std::size_t colon = line.find(':');
  const std::size_t hash = line.find('#', colon);
  std::string out = line.substr(0, colon + 1) + " " + value;
  if (hash != std::string::npos)
    out += "  " + line.substr(hash);
  return out;
}

}  // namespace

std::string tunedPrimitiveText(const MotionPrimitive& primitive, const std::string& folder) {
  const std::string text = util::readFile(primitive.file());
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
  }
  // each task's lines: from its own line to the next task's (file lines are 1-based)
  std::map<std::string, double> values;
  for (const util::Parameter& p : primitive.tunables())
    values[p.name] = p.value();
  const std::vector<TaskSpec>& tasks = primitive.tasks();
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (tasks[t].tunable.empty())
      continue;
    const std::size_t from = static_cast<std::size_t>(std::max(tasks[t].line, 1)) - 1;
    const std::size_t to = t + 1 < tasks.size()
                               ? static_cast<std::size_t>(std::max(tasks[t + 1].line, 1)) - 1
                               : lines.size();
    for (const auto& [field, bounds] : tasks[t].tunable) {
      const double value = values.at(tasks[t].name + "." + field);
      bool written = false;
      const std::regex entry("(precision:\\s*\\{[^}]*\\b" + field + ":\\s*)([-+0-9.eE]+)");
      for (std::size_t i = from; i < to && i < lines.size() && !written; ++i) {
        std::smatch m;
        if (std::regex_search(lines[i], m, entry)) {
          lines[i] = m.prefix().str() + m[1].str() + number(value) + m.suffix().str();
          written = true;
        }
      }
      if (!written)
        throw util::InputError(util::SourceLocation{primitive.file(), tasks[t].line, 0},
                               "cannot find the entry '" + field + ": value' of " + tasks[t].name +
                                   "." + field + " in its task's precision: map");
    }
  }
  // paths relative to the file's new folder
  // (an empty folder is the current one: fs::absolute("") is an error)
  auto absoluteFolder = [](const fs::path& f) {
    return fs::absolute(f.empty() ? fs::path(".") : f);
  };
  const fs::path old_folder = absoluteFolder(fs::path(primitive.file()).parent_path());
  const fs::path new_folder = absoluteFolder(fs::path(folder));
  for (std::string& l : lines)
    for (const char* key : {"domain", "scenarios"}) {
      const std::string prefix = std::string(key) + ":";
      if (l.compare(0, prefix.size(), prefix) != 0)
        continue;
      std::string value = l.substr(prefix.size());
      value = value.substr(0, value.find('#'));
      value.erase(0, value.find_first_not_of(" \t\""));
      value.erase(value.find_last_not_of(" \t\"") + 1);
      const fs::path target = (old_folder / value).lexically_normal();
      // relative while the two folders share more than the root, so a tree moves as one
      const bool near = std::distance(target.begin(), target.end()) > 1 &&
                        std::distance(new_folder.begin(), new_folder.end()) > 1 &&
                        *std::next(target.begin()) == *std::next(new_folder.begin());
      const std::string relative = target.lexically_relative(new_folder).string();
      l = withValue(l, "\"" + (near && !relative.empty() ? relative : target.string()) + "\"");
    }
  std::string out;
  for (const std::string& l : lines)
    out += l + "\n";
  return out;
}

}  // namespace nidplan::motion
