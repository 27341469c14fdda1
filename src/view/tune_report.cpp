#include "nidplan/view/tune_report.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "nidplan/tuning/objective.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/util/thread_pool.h"
#include "nidplan/view/trajectory_page.h"
#include "page_template.h"
#include "view_assets.h"

namespace nidplan::view {
namespace {

using nlohmann::json;

// The tuned primitive: the expert's with the best candidate's precisions, as the tuned file has.
motion::MotionPrimitive bestPrimitive(const motion::MotionPrimitive& expert,
                                      const std::vector<tuning::TunedPrecision>& precisions) {
  motion::MotionPrimitive best = expert;
  for (const tuning::TunedPrecision& p : precisions)
    best.setPrecision(p.name, p.best);
  return best;
}

// One trial's data in the trajectory page's schema. The planning time is left out: it is the
// one value that differs from run to run, and a resumed run writes the same report.
json trialJson(const tuning::TrialContext& context, const motion::MotionPrimitive& primitive,
               std::size_t k, const sim::TrialResult& trial, const std::string& who) {
  const motion::Scene& scene = context.scenes[k];
  TrajectoryPageInput page;
  page.title = std::filesystem::path(scene.file).filename().string() + ": " + who;
  page.scene = &scene;
  page.primitive = &primitive;
  page.bindings = primitive.defaultBindings(scene);
  page.plan = &trial.plan;
  page.trial = &trial;
  page.time_step = context.settings.world.time_step;
  json data = json::parse(trajectoryPageData(page));
  data["measures"].erase("seconds");
  return data;
}

json contestantsJson(const tuning::TuneExperimentResult& r) {
  json rows = json::array();
  for (const tuning::Contestant& c : r.contestants) {
    const tuning::Measures& m = c.measures;
    rows.push_back({{"name", c.name},
                    {"gamma", c.gamma},
                    {"objective", c.objective},
                    {"s", m.s},
                    {"d", m.d},
                    {"c", m.c},
                    {"m", m.m},
                    {"l", m.l},
                    {"i", m.i},
                    {"g", m.g}});
  }
  return rows;
}

json precisionsJson(const tuning::TuneExperimentResult& r) {
  json rows = json::array();
  for (const tuning::TunedPrecision& p : r.precisions)
    rows.push_back(
        {{"name", p.name}, {"expert", p.expert}, {"best", p.best}, {"min", p.min}, {"max", p.max}});
  return rows;
}

json plotsJson(const tuning::TuneExperimentResult& r) {
  json plots = json::array();
  for (const auto& [file, svg] : r.plots)
    plots.push_back({{"file", std::filesystem::path(file).filename().string()}, {"svg", svg}});
  return plots;
}

// Without the output folder: a run and its resumed or uninterrupted twin write the same page.
std::string reportTitle(const tuning::TuneExperimentSettings& s,
                        const tuning::TuneExperimentResult& r) {
  return "nidplan tune " + r.action + ": " + std::to_string(r.expert_scenarios.size()) +
         " scenarios, " + std::to_string(s.evaluations) + " evaluations x " +
         std::to_string(s.restarts) + " restarts" +
         (s.objective == tuning::Objective::Gamma
              ? ""
              : ", objective " + std::string(tuning::objectiveName(s.objective)));
}

}  // namespace

std::string tuneReportData(const tuning::TuneExperimentSettings& s,
                           const tuning::TuneExperimentResult& r) {
  const motion::MotionPrimitive expert = motion::MotionPrimitive::fromFile(s.primitive_file);
  const motion::MotionPrimitive best = bestPrimitive(expert, r.precisions);
  sim::TrialSettings trial = s.trial;
  trial.execution.record_every = kPageFrameSteps;
  const tuning::TrialContext context =
      tuning::TrialContext::load(expert, s.scenarios, s.domain, trial);
  // run 2k is scenario k with the best precisions, 2k + 1 with the expert's, each seeded as
  // summary.md's table by scenario (tuning::scenarioOutcomes) seeds it
  const std::size_t n = context.scenes.size();
  std::vector<json> trials(2 * n);
  util::ThreadPool pool(s.threads);
  pool.parallelFor(2 * n, [&](std::size_t j) {
    const motion::MotionPrimitive& p = j % 2 == 0 ? best : expert;
    const sim::TrialResult t = tuning::runScenario(context, p, j / 2, 0.0, 0, s.seed);
    trials[j] = trialJson(context, p, j / 2, t, j % 2 == 0 ? "best candidate" : "expert");
  });
  json scenarios = json::array();
  for (std::size_t k = 0; k < n; ++k)
    scenarios.push_back(
        {{"name", std::filesystem::path(context.scenes[k].file).filename().string()},
         {"best", std::move(trials[2 * k])},
         {"expert", std::move(trials[2 * k + 1])}});

  json data;
  data["schema"] = kPageSchema;
  data["title"] = reportTitle(s, r);
  data["primitive"] = s.primitive_file;
  data["action"] = r.action;
  data["physics"] = s.trial.physics;
  data["grasp"] = r.grasp;
  data["objective"] = tuning::objectiveName(s.objective);  // what the contestants' "objective" is
  data["plots"] = plotsJson(r);
  data["contestants"] = contestantsJson(r);
  data["precisions"] = precisionsJson(r);
  data["scenarios"] = std::move(scenarios);
  return data.dump();
}

std::string tuneReportPage(const tuning::TuneExperimentSettings& settings,
                           const tuning::TuneExperimentResult& result) {
  return detail::fillPage(assets::kTuneReportTemplate, reportTitle(settings, result),
                          tuneReportData(settings, result));
}

}  // namespace nidplan::view
