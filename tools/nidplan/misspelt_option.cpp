#include "misspelt_option.h"

#include <algorithm>
#include <vector>

namespace nidplan::cli {

namespace {

// Levenshtein's edit distance.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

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
    std::string nearest;
    std::size_t best = 0;
    for (const std::string& k : known) {
      const std::size_t d = editDistance(name, k);
      if (nearest.empty() || d < best) {
        nearest = k;
        best = d;
      }
    }
    // close enough to be a typo: at most two edits, and not most of the word
    if (!nearest.empty() && best <= 2 && 3 * best <= name.size())
      message += " (did you mean --" + nearest + "?)";
    return message;
  }
  return std::nullopt;
}

}  // namespace nidplan::cli
