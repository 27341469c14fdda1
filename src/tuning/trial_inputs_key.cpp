#include "nidplan/tuning/trial_inputs_key.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/util/atomic_file.h"

namespace nidplan::tuning {

std::vector<std::string> sceneFiles(const std::vector<std::string>& scenario_paths,
                                    const TrialContext& context) {
  std::vector<std::string> files = expandScenarioPaths(scenario_paths);
  auto add = [&files](const std::string& f) {
    if (std::find(files.begin(), files.end(), f) == files.end())
      files.push_back(f);
  };
  for (const motion::Scene& scene : context.scenes) {
    add(scene.robot_file);
    for (const motion::Link& link : scene.robot->links())  // a robot's meshes are its geometry
      for (const motion::CollisionShape& s : link.shapes)
        if (s.mesh)
          add(s.mesh->file);
  }
  return files;
}

std::string trialInputsKey(const TrialInputs& inputs, const sim::TrialSettings& trial,
                           const motion::MotionPrimitive& primitive, const TrialContext& context) {
  std::string key;
  auto settings = [&key](const char* owner, const util::ParameterSet& now) {
    for (const util::Parameter& p : now) {
      char item[128];
      std::snprintf(item, sizeof item, "%s %s=%.17g;", owner, p.name.c_str(), p.value());
      key += item;
    }
  };
  if (trial.planner != "aico")
    key += "planner " + inputs.planner + ";";
  if (!trial.physics)
    key += "motion only;";
  else  // version 1 (Bullet's own object shapes) and 3 are settings beside the default
    key += "physics " + std::to_string(sim::physicsVersion(trial)) + ";";
  settings("aico", trial.aico.parameters());
  if (trial.planner != "aico")
    settings("ompl", trial.ompl.parameters());
  std::vector<std::string> files = sceneFiles(inputs.scenario_paths, context);
  files.insert(files.begin(), inputs.primitive_file);
  files.insert(files.end(), inputs.extra_files.begin(), inputs.extra_files.end());
  const std::string domain =
      inputs.domain_option.empty() ? primitive.domainFolder() : inputs.domain_option;
  if (trial.physics && !domain.empty()) {
    const relational::io::DomainFiles d = relational::io::DomainFiles::inFolder(domain);
    files.insert(files.end(), {d.symbols, d.rules, d.state, d.reward});
    if (relational::io::hasObjectNames(d))  // the names the trials' states speak in
      files.push_back(d.objects);
  }
  return key + "inputs " + filesHash(files);
}

std::string filesHash(const std::vector<std::string>& files) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const std::string& f : files) {
    const std::string text = util::readFile(f);
    const std::string length = std::to_string(text.size()) + ":";
    for (const unsigned char c : length + text)
      h = (h ^ c) * 1099511628211ull;
  }
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(h));
  return hash;
}

std::string plannerHint(const std::string& difference) {
  if (difference.find("none in the checkpoint, 'planner ") == std::string::npos)
    return "";
  return " (its trials ran on AICO alone: resume it with --motion-planner aico)";
}

}  // namespace nidplan::tuning
