#include "nidplan/util/key_difference.h"

#include <algorithm>
#include <vector>

namespace nidplan::util {
namespace {

std::vector<std::string> items(const std::string& key) {
  std::vector<std::string> out;
  for (std::size_t from = 0; from <= key.size();) {
    std::size_t end = key.find(';', from);
    if (end == std::string::npos)
      end = key.size();
    if (end > from)
      out.push_back(key.substr(from, end - from));
    from = end + 1;
  }
  return out;
}

// The first item of `a` that `b` does not hold, quoted, or "none".
std::string firstMissing(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (const std::string& x : a)
    if (std::find(b.begin(), b.end(), x) == b.end())
      return "'" + x + "'";
  return "none";
}

}  // namespace

std::string keyDifference(const std::string& checkpoint, const std::string& now) {
  const std::vector<std::string> was = items(checkpoint), is = items(now);
  const std::string only_was = firstMissing(was, is), only_is = firstMissing(is, was);
  if (only_was == "none" && only_is == "none")
    return "";
  return only_was + " in the checkpoint, " + only_is + " now";
}

}  // namespace nidplan::util
