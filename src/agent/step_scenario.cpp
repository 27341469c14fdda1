#include "nidplan/agent/step_scenario.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "nidplan/motion/scene_writer.h"
#include "nidplan/util/error.h"

namespace nidplan::agent {

motion::Scene stepScenario(const motion::Scene& met, const motion::MotionPrimitive& primitive,
                           const std::map<std::string, std::string>& bindings) {
  motion::Scene out = met;
  out.overlap_tolerance = motion::kRecordedOverlapTolerance;
  std::vector<std::string> targets;  // the bound objects, in the arguments' order
  for (const std::string& a : primitive.arguments()) {
    const auto b = bindings.find(a);
    if (a != primitive.heldArgument() && b != bindings.end())
      targets.push_back(b->second);
  }
  for (motion::SceneObject& o : out.objects) {
    const bool bound = std::find(targets.begin(), targets.end(), o.name) != targets.end();
    if (bound && o.role != motion::ObjectRole::Held && o.role != motion::ObjectRole::Support)
      o.role = motion::ObjectRole::Target;
    else if (!bound && o.role == motion::ObjectRole::Target)
      o.role = motion::ObjectRole::Obstacle;
  }
  // the targets first, in the arguments' order; the others as they were
  auto rank = [&](const motion::SceneObject& o) {
    const auto t = std::find(targets.begin(), targets.end(), o.name);
    return o.role == motion::ObjectRole::Target ? t - targets.begin()
                                                : static_cast<std::ptrdiff_t>(targets.size());
  };
  std::stable_sort(out.objects.begin(), out.objects.end(),
                   [&](const motion::SceneObject& x, const motion::SceneObject& y) {
                     return rank(x) < rank(y);
                   });
  return out;
}

StepScenarioFiles stepScenarioFiles(const std::vector<LoopTrial>& trials, const std::string& dir) {
  StepScenarioFiles out;
  const std::size_t width = std::max<std::size_t>(2, std::to_string(trials.size()).size());
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const std::string n = std::to_string(k + 1);
    for (std::size_t i = 0; i < trials[k].result.steps.size(); ++i) {
      const LoopStep& s = trials[k].result.steps[i];
      if (s.scenario.empty()) {
        ++out.without_scene;
        continue;
      }
      const std::string action = s.action_text.substr(0, s.action_text.find('('));
      const std::string file =
          (std::filesystem::path(dir) / ("trial-" + std::string(width - n.size(), '0') + n +
                                         "-step-" + std::to_string(i + 1) + "-" + action + ".yaml"))
              .string();
      const std::string where =
          "trial " + n + ", step " + std::to_string(i + 1) + ", " + s.action_text;
      try {
        // read back where it goes: the robot's path made relative, and the scene checked
        const motion::Scene scene = motion::Scene::fromText(s.scenario, file);
        out.files.emplace_back(file, "# " + where + " of `nidplan run`: the desired outcome " +
                                         (s.succeeded() ? "observed" : "not observed") + "\n" +
                                         motion::sceneYaml(scene, file));
      } catch (const util::InputError& e) {
        out.refused.push_back(where + ": " + e.message());
      }
    }
  }
  return out;
}

}  // namespace nidplan::agent
