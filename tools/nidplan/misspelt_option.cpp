#include "misspelt_option.h"

#include <algorithm>
#include <vector>

#include "nidplan/util/nearest_name.h"

namespace nidplan::cli {

namespace {

std::vector<std::string> longNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (const std::string& n : o->get_lnames())
      names.push_back(n);
  return names;
}

}  // namespace

std::optional<std::string> misspeltOption(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* sub = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (!sub) {
      for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
        if (s->get_name() == a)
          sub = s;
      continue;
    }
    if (a == "--")
      return std::nullopt;
    if (a.size() < 3 || a.compare(0, 2, "--") != 0)
      continue;
    const std::string name =
        a.substr(2, a.find('=') == std::string::npos ? std::string::npos : a.find('=') - 2);
    std::vector<std::string> known = longNames(*sub);
    const std::vector<std::string> global = longNames(app);
    known.insert(known.end(), global.begin(), global.end());
    if (std::find(known.begin(), known.end(), name) != known.end())
      continue;
    std::string message = "unknown option --" + name + " for nidplan " + sub->get_name();
    if (const auto nearest = util::nearestName(name, known))
      message += " (did you mean --" + *nearest + "?)";
    return message;
  }
  return std::nullopt;
}

}  // namespace nidplan::cli
