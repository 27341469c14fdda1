// A tune checkpoint (version 1, or 2 with restarts side by side), as `tune --resume` reads it
// before any trial (tuning::checkResumable).
// The reader compares the checkpoint's settings with the run's before it reads the body, so the
// target takes the run's settings from the input's own "settings" whenever they describe a run
// (and the defaults otherwise): mutations then reach the log, the restarts' bests, the search's
// saved state, the incumbent and the consistency checks, not only the settings check.
#include <algorithm>

#include "checkpoint_file.h"
#include "nidplan/tuning/tuning_run.h"

namespace {

using nidplan::tuning::NoiseHandling;
using nidplan::tuning::OptimizerKind;
using nidplan::tuning::SearchBox;
using nidplan::tuning::TuningSettings;
using nlohmann::json;

// Bounds on what a run's settings may ask of the target (lambda allocates that many candidates).
constexpr int kMaxLambda = 256;
constexpr std::size_t kMaxDimension = 64;

bool whole(const json& s, const char* name, double max) {
  return s.contains(name) && s[name].is_number_unsigned() && s[name].get<double>() <= max;
}

bool vectorOf(const json& j, Eigen::VectorXd& v) {
  if (!j.is_array() || j.empty() || j.size() > kMaxDimension ||
      !std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_number(); }))
    return false;
  v.resize(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return true;
}

// The noise handling the settings name, with its settings; false if they name none or bad ones.
bool handlingOf(const json& s, TuningSettings& t) {
  if (s.contains("reevaluate")) {
    t.noise_handling = NoiseHandling::Reevaluate;
    return s["reevaluate"] == true;
  }
  if (!s.contains("noise_handling"))
    return true;
  if (!s["noise_handling"].is_string() || !s.contains("noise_settings") ||
      !s["noise_settings"].is_object())
    return false;
  t.noise_handling = nidplan::tuning::noiseHandlingFromName(s["noise_handling"].get<std::string>());
  nidplan::util::ParameterSet p = t.handling.parameters();
  for (const auto& [name, value] : s["noise_settings"].items()) {
    if (!value.is_number())
      return false;
    p.set(name, value.get<double>());
  }
  return true;
}

// The run the settings describe; false (the defaults kept) when they describe none.
bool runOf(const json& cp, TuningSettings& t, SearchBox& box) {
  if (!cp.is_object() || !cp.contains("settings") || !cp["settings"].is_object())
    return false;
  const json& s = cp["settings"];
  if (!s.contains("optimizer") || !s["optimizer"].is_string() || !whole(s, "lambda", kMaxLambda) ||
      !whole(s, "evaluations", 1e9) || !whole(s, "restarts", 1e4) || !whole(s, "seed", 1.8e19) ||
      !whole(s, "scenarios", 1e6) || !s.contains("grasp") || !s["grasp"].is_boolean() ||
      !s.contains("sigma0") || !s["sigma0"].is_number() || !s.contains("lower") ||
      !s.contains("upper"))
    return false;
  t.optimizer = s["optimizer"] == "mc" ? OptimizerKind::MonteCarlo : OptimizerKind::Cma;
  t.lambda = s["lambda"].get<int>();
  t.evaluations = s["evaluations"].get<std::size_t>();
  t.restarts = s["restarts"].get<std::size_t>();
  t.seed = s["seed"].get<std::uint64_t>();
  t.scenarios = s["scenarios"].get<std::size_t>();
  t.grasp = s["grasp"].get<bool>();
  t.sigma0 = s["sigma0"].get<double>();
  if (s.contains("evaluation") && s["evaluation"].is_string())
    t.evaluation_key = s["evaluation"].get<std::string>();
  if (s.contains("objective")) {
    if (!s["objective"].is_string())
      return false;
    t.objective = nidplan::tuning::objectiveFromName(s["objective"].get<std::string>());
  }
  return t.lambda > 0 && vectorOf(s["lower"], box.lower) && vectorOf(s["upper"], box.upper) &&
         box.lower.size() == box.upper.size() && handlingOf(s, t);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = nidplan::fuzz::text(data, size);
  nidplan::fuzz::expectOnlyInputErrors([&] {
    TuningSettings settings;
    SearchBox box{Eigen::VectorXd::Constant(2, -3.0), Eigen::VectorXd::Constant(2, 9.0)};
    if (!runOf(nidplan::fuzz::jsonOrNull(text), settings, box)) {
      settings = TuningSettings();
      box = {Eigen::VectorXd::Constant(2, -3.0), Eigen::VectorXd::Constant(2, 9.0)};
    }
    settings.checkpoint = nidplan::fuzz::writeInputFile("checkpoint-cma.json", text);
    nidplan::tuning::checkResumable(settings, box);
  });
  return 0;
}
