#include "nidplan/tuning/rate_checkpoint.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "checkpoint_file.h"
#include "nidplan/tuning/trial_inputs_key.h"
#include "nidplan/util/json_integer.h"
#include "nidplan/util/key_difference.h"

namespace nidplan::tuning {

namespace {

using nlohmann::json;

detail::CheckpointFile checkpointFile(const std::string& path, const std::string& command) {
  return {path, command, "a run stopped before its first measurement leaves none"};
}

}  // namespace

void writeRateCheckpoint(const std::string& path, const std::string& command,
                         const std::string& key, const std::vector<SuccessCount>& counts) {
  json measured = json::array();
  for (const SuccessCount& c : counts)
    measured.push_back({c.runs, c.successes, c.unstable});
  checkpointFile(path, command).write(json{{"version", 1}, {"key", key}, {"measured", measured}});
}

std::vector<SuccessCount> resumedRates(const std::string& path, const std::string& command,
                                       const std::string& key, std::size_t max) {
  const detail::CheckpointFile file = checkpointFile(path, command);
  const json cp = file.read();
  if (util::jsonInteger<int>(cp["version"]) != 1 || !cp.contains("key") || !cp["key"].is_string() ||
      !cp.contains("measured") || !cp["measured"].is_array())
    throw file.error("not a checkpoint of nidplan " + command);
  const std::string was = cp["key"].get<std::string>();
  if (was != key) {
    const std::string what = util::keyDifference(was, key);
    throw file.error("the checkpoint belongs to a run with other settings" +
                     (what.empty() ? std::string() : ": " + what) + plannerHint(what));
  }
  std::vector<SuccessCount> out;
  for (const json& m : cp["measured"]) {
    const std::string at = "damaged checkpoint: measurement " + std::to_string(out.size() + 1);
    if (out.size() >= max)
      throw file.error(at + " is beyond the run's " + std::to_string(max));
    if (!m.is_array() || m.size() != 3 ||
        !std::all_of(m.begin(), m.end(), [](const json& v) { return v.is_number_unsigned(); }))
      throw file.error(at + " is not [runs, successes, physics unstable] in counts");
    const SuccessCount c{util::jsonInteger<std::size_t>(m[0]), util::jsonInteger<std::size_t>(m[1]),
                         util::jsonInteger<std::size_t>(m[2])};
    if (c.successes > c.runs || c.unstable > c.runs)
      throw file.error(at + " holds more successes or physics-unstable runs than runs");
    out.push_back(c);
  }
  return out;
}

}  // namespace nidplan::tuning
