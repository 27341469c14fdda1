#include "nidplan/view/loop_page.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/view/trajectory_page.h"
#include "page_data.h"

namespace nidplan::view {
namespace {

using nlohmann::json;

std::string outcomeText(const agent::LoopStep& s) {
  if (s.observed_outcome < 0)
    return "noise";
  return "outcome " + std::to_string(s.observed_outcome + 1) +
         (s.succeeded() ? " (desired)" : " (not the desired one)");
}

}  // namespace

std::string loopPageData(const LoopPageInput& in) {
  if (in.trial == nullptr || in.domain == nullptr)
    throw std::invalid_argument("a loop page needs the trial and its domain");
  const motion::Scene& scene = in.trial->world;
  const agent::LoopResult& r = in.trial->result;
  const relational::Domain& d = *in.domain;
  auto state = [&](const relational::State& s) {
    return relational::io::writeStateLiterals(s, d.symbols, d.objects);
  };
  std::vector<std::string> dynamic;
  for (const motion::SceneObject& o : scene.objects)
    if (o.role != motion::ObjectRole::Support)
      dynamic.push_back(o.name);
  const int hand = scene.robot->hasLink(in.hand_link) ? scene.robot->linkIndex(in.hand_link) : -1;
  detail::PageFrames frames(scene, hand, Eigen::Vector3d::Zero(), dynamic, in.time_step);

  json actions = json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const agent::LoopStep& s = r.steps[i];
    const int first = frames.frameCount();
    if (s.executed)
      frames.addExecution(s.execution, static_cast<int>(i));
    json a;
    a["caption"] = std::to_string(i + 1) + ". " + s.action_text;
    a["action"] = s.action_text;
    a["primitive"] = s.primitive_file;
    a["change"] = s.observed_change;
    a["outcome"] = outcomeText(s);
    a["succeeded"] = s.succeeded();
    a["before"] = state(s.before);
    a["after"] = state(s.after);
    a["notes"] = s.notes;
    a["executed"] = s.executed;
    a["first_frame"] = first;
    a["frames"] = frames.frameCount() - first;
    a["measures"] = json::parse(motion::measuresJson(s.plan));
    if (s.grasp)
      a["grasp"] = {{"object", s.grasp_object}, {"g", s.grasp->g}, {"held", s.took_hold}};
    if (s.executed)
      a["execution"] = detail::executionJson(s.execution);
    actions.push_back(a);
  }
  if (frames.frameCount() == 0)  // no action moved: the world as it stood
    frames.addTrajectory(Eigen::MatrixXd(), 0.0, -1);

  json data;
  data["schema"] = kPageSchema;
  data["title"] = in.title;
  data["scene"] = scene.file;
  frames.writeTo(data);
  data["targets"] = json::array();
  data["actions"] = actions;
  const bool goal = r.status == agent::LoopStatus::GoalReached;
  json verdict;
  verdict["success"] = goal;
  verdict["text"] = std::string(agent::toString(r.status)) + " after " +
                    std::to_string(r.steps.size()) + " actions" +
                    (r.reason.empty() ? "" : ": " + r.reason);
  verdict["failures"] = json::array();
  verdict["report"] = json::array();
  verdict["start"] = state(r.start);
  verdict["final"] = state(r.final_state);
  data["verdict"] = verdict;
  return data.dump();
}

std::string loopPage(const LoopPageInput& input) {
  return pageAround(input.title, loopPageData(input));
}

}  // namespace nidplan::view
