#include "nidplan/util/nearest_name.h"

#include <algorithm>

#include "nidplan/util/error.h"

namespace nidplan::util {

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

std::optional<std::string> nearestName(const std::string& name,
                                       const std::vector<std::string>& known) {
  std::string nearest;
  std::size_t best = 0;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(name, k);
    if (nearest.empty() || d < best) {
      nearest = k;
      best = d;
    }
  }
  if (!nearest.empty() && best <= 2 && 3 * best <= name.size())
    return nearest;
  return std::nullopt;
}

std::size_t choiceIndex(const std::string& option, const std::string& name,
                        const std::vector<std::string>& choices) {
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (name == choices[i])
      return i;
    list += (list.empty() ? "" : ", ") + choices[i];
  }
  const std::optional<std::string> meant = nearestName(name, choices);
  throw InputError(option + " is one of " + list + ", got '" + name + "'" +
                   (meant ? " (did you mean '" + *meant + "'?)" : std::string()));
}

}  // namespace nidplan::util
