// nidplan run DOMAIN --world WORLD --primitives DIR: the integrated loop:
// the relational planner chooses an action for the state read off the physics world, the
// action's motion primitive is planned and executed there, the state is read again, replan.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "motion_settings.h"
#include "nidplan/agent/loop_checkpoint.h"
#include "nidplan/agent/loop_trials.h"
#include "nidplan/agent/parallel_loop_trials.h"
#include "nidplan/agent/primitive_folder.h"
#include "nidplan/agent/step_scenario.h"
#include "nidplan/relational/io/experience_file.h"
#include "nidplan/relational/io/object_numbers.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/relational/io/trajectory_file.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/stop_request.h"
#include "nidplan/util/trial_executor.h"
#include "nidplan/view/loop_page.h"
#include "nidplan/view/trajectory_page.h"
#include "option_checks.h"
#include "planner_options.h"
#include "problem_input.h"

namespace nidplan::cli {

namespace {

struct RunOptions {
  ProblemInput input;
  PlannerOptions planner;
  std::string world;
  std::string primitives;
  std::vector<std::string> tuned;  // ACTION=PRECISIONS_FILE
  std::string motion_planner = "aico+ompl";
  MotionSettings motion;
  double time_limit = 0;  // seconds per decision, 0: none
  int max_steps = 20;
  int trials = 1;
  double noise = 0.0;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  // 0: all cores
  bool json = false;
  std::string experience;    // write the observed (state, action, next state) triples here
  std::string trajectories;  // a folder: each trial as a libPRADA trajectory
  std::string scenes;        // a folder: each step's scene as a scenario of its primitive
  std::string html;          // the first trial's page
  std::string checkpoint;    // the trials ended so far, after each
  bool resume = false;       // continue from the checkpoint
};

std::string stateText(const relational::State& s, const relational::Domain& d) {
  return relational::io::writeStateLiterals(s, d.symbols, d.objects);
}

std::string outcomeText(const agent::LoopStep& s) {
  if (s.observed_outcome < 0)
    return "noise";
  return "outcome " + std::to_string(s.observed_outcome + 1) +
         (s.succeeded() ? " (desired)" : " (not the desired one)");
}

nlohmann::json trialJson(const agent::LoopTrial& t, const relational::Domain& d) {
  using nlohmann::json;
  const agent::LoopResult& r = t.result;
  json steps = json::array();
  for (const agent::LoopStep& s : r.steps) {
    const motion::TrajectoryMeasures& m = s.plan.measures;
    json step = {
        {"action", s.action_text},
        {"primitive", s.primitive_file},
        {"bindings", s.bindings},
        {"planner_value", s.decision.value},
        {"motion_planner", s.plan.planner},
        {"measures", {{"d", m.d}, {"c", m.c}, {"m", m.m}, {"l", m.l}, {"i", m.i}, {"s", m.s}}},
        {"motion_success", s.motion_success},
        {"executed", s.executed},
        {"observed_change", s.observed_change},
        {"observed_outcome", s.observed_outcome},
        {"desired_outcome", s.desired_outcome},
        {"predicted_probability", s.predicted_probability},
        {"succeeded", s.succeeded()},
        {"took_hold", s.took_hold},
        {"notes", s.notes},
        {"before", stateText(s.before, d)},
        {"after", stateText(s.after, d)},
        {"decision_seconds", s.decision_seconds},
        {"motion_seconds", s.plan.seconds},
        {"physics_seconds", s.physics_seconds}};
    if (s.executed)
      step["execution"] = s.execution.reportLines();
    if (s.grasp)
      step["grasp"] = {{"object", s.grasp_object}, {"g", s.grasp->g}, {"drift", s.grasp->drift}};
    steps.push_back(step);
  }
  json objects = json::object();  // where each object started
  for (const motion::SceneObject& o : t.world.objects) {
    const Eigen::Vector3d p = o.pose().translation();
    objects[o.name] = {p.x(), p.y(), p.z()};
  }
  return {{"seed", t.seed},
          {"objects", objects},
          {"status", agent::toString(r.status)},
          {"reason", r.reason},
          {"goal_reached", r.status == agent::LoopStatus::GoalReached},
          {"start", stateText(r.start, d)},
          {"start_difference", r.start_difference},
          {"unmapped_objects", r.unmapped_objects},
          {"final", stateText(r.final_state, d)},
          {"steps", steps}};
}

nlohmann::json toJson(const std::vector<nlohmann::json>& trials,
                      const agent::LoopTrialsSummary& summary, const planning::Planner& planner,
                      const RunOptions& o) {
  using nlohmann::json;
  json params = json::object();
  for (const auto& p : planner.parameters().all())
    params[p.name] = p.value();
  json all = json::array();
  for (const json& t : trials)
    all.push_back(t);
  json actions = json::array();
  for (const agent::ActionTally& a : summary.actions) {
    const auto [low, high] = a.interval();
    actions.push_back({{"action", a.action},
                       {"taken", a.taken},
                       {"desired", a.desired},
                       {"rate", a.rate()},
                       {"rate_low", low},
                       {"rate_high", high},
                       {"predicted", a.predicted},
                       {"calibration", a.calibration()}});
  }
  return {{"domain", o.input.describe()},
          {"world", o.world},
          {"planner", planner.name()},
          {"parameters", params},
          {"motion_planner", o.motion_planner},
          {"seed", o.seed},
          {"noise", o.noise},
          {"trials", all},
          {"summary",
           {{"trials", summary.trials},
            {"goal_reached", summary.goals},
            {"mean_actions", summary.mean_actions},
            {"actions", actions}}}};
}

void printStep(const agent::LoopStep& s, std::size_t k) {
  std::string grasp = "";
  if (s.grasp)
    grasp = "g " + std::to_string(s.grasp->g);
  std::printf("  %2zu. %-22s %-10s %6.0f ms  %-4s %-7s %-40s %s\n", k, s.action_text.c_str(),
              s.plan.planner.c_str(), 1e3 * s.plan.seconds, s.motion_success ? "ok" : "fail",
              grasp.c_str(), s.observed_change.c_str(), outcomeText(s).c_str());
  for (const std::string& n : s.notes)
    std::printf("      %s\n", n.c_str());
}

void printStepHeader() {
  std::printf("\n  %2s  %-22s %-10s %9s  %-4s %-7s %-40s %s\n", "", "action", "motion", "time",
              "eq.", "grasp", "observed change", "rule outcome");
}

/// DIR/trial-01.dat ... (as many digits as the count needs, at least two), then
/// DIR/objects.dat.
std::vector<std::string> trajectoryFiles(const std::string& dir, int trials) {
  const int width = std::max(2, static_cast<int>(std::to_string(trials).size()));
  std::vector<std::string> files;
  for (int k = 1; k <= trials; ++k) {
    std::string n = std::to_string(k);
    files.push_back(dir + "/trial-" + std::string(width - n.size(), '0') + n + ".dat");
  }
  files.push_back(dir + "/" + relational::io::kObjectNamesFile);
  return files;
}

/// Each trial as one trajectory in libPRADA's form, its objects numbered (libPRADA reads
/// numbers only) and named by DIR/objects.dat, all written at once.
void writeTrajectories(const std::string& dir, const std::vector<agent::LoopTrial>& trials,
                       const relational::Domain& domain) {
  const relational::ObjectTable numbers = relational::io::numberedObjects(domain.objects);
  const std::vector<std::string> names = trajectoryFiles(dir, static_cast<int>(trials.size()));
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const agent::LoopResult& r = trials[k].result;
    std::vector<relational::io::Experience> steps;
    for (const agent::LoopStep& s : r.steps)
      steps.push_back({s.before, s.action, s.after, ""});
    files.emplace_back(
        names[k], steps.empty() ? "# t=0\n" + relational::io::writePradaState(
                                                  r.start, domain.symbols, numbers)
                                : relational::io::writeTrajectory(steps, domain.symbols, numbers));
  }
  files.emplace_back(names.back(), relational::io::writeObjectNames(domain.objects));
  std::filesystem::create_directories(dir);
  util::writeFilesAtomically(files);
}

/// Each step's scene as a scenario of its primitive (agent::stepScenarioFiles), all written at
/// once; the steps left out said on stderr.
void writeScenes(const std::string& dir, const std::vector<agent::LoopTrial>& trials, bool say) {
  const agent::StepScenarioFiles scenes = agent::stepScenarioFiles(trials, dir);
  std::filesystem::create_directories(dir);
  util::writeFilesAtomically(scenes.files);
  for (const std::string& r : scenes.refused)
    std::fprintf(stderr, "nidplan run: --scenes: not kept, the scenario reader refuses it: %s\n",
                 r.c_str());
  if (scenes.without_scene > 0)
    std::fprintf(stderr,
                 "nidplan run: --scenes: %zu steps of resumed trials have no scene (their "
                 "checkpoint was written before the loop kept them)\n",
                 scenes.without_scene);
  if (say)
    std::printf("wrote %zu scenes to %s\n", scenes.files.size(), dir.c_str());
}

/// Per action: the observed rate of its desired outcome with its Wilson 95% interval, beside
/// the rate the rules predicted, and whether the prediction lies in the interval.
void printCalibration(const agent::LoopTrialsSummary& summary) {
  std::printf("\n%-16s %6s %8s %6s %16s %10s   (! above: not the desired outcome)\n", "action",
              "taken", "desired", "rate", "95% interval", "predicted");
  for (const agent::ActionTally& a : summary.actions) {
    const auto [low, high] = a.interval();
    char interval[32];
    std::snprintf(interval, sizeof interval, "[%.2f, %.2f]", low, high);
    const int c = a.calibration();
    std::printf("%-16s %6d %8d %6.2f %16s %10.2f   %s\n", a.action.c_str(), a.taken, a.desired,
                a.rate(), interval, a.predicted,
                c == 0  ? "within"
                : c > 0 ? "rules too optimistic"
                        : "rules too pessimistic");
  }
}

/// The checks of --checkpoint and --resume, before anything runs.
void checkCheckpointOptions(const RunOptions& o, const std::vector<std::string>& inputs) {
  if (o.resume && o.checkpoint.empty())
    throw util::InputError("--resume continues from the file of --checkpoint FILE: give it");
  if (o.checkpoint.empty())
    return;
  if (!o.html.empty())
    throw util::InputError(
        "--html and --checkpoint: the page shows the first trial's motions, which a checkpoint "
        "does not keep; write the page in a run of its own");
  for (const std::string& out : {o.experience, o.html})
    if (out == o.checkpoint)
      throw util::InputError("--checkpoint " + o.checkpoint + " is an output of the run too");
  util::checkWritable(o.checkpoint);
  util::checkNotAnInput(o.checkpoint, inputs);
}

int run(const RunOptions& o) {
  // the objects are the world's: a goal may name one the domain's state file lacks
  const motion::Scene world = motion::Scene::fromFile(o.world);
  ProblemInput input = o.input;
  for (const motion::SceneObject& object : world.objects)
    input.more_objects.push_back(object.name);
  const LoadedProblem loaded = loadProblem(input);
  const relational::Domain& domain = loaded.domain;
  const planning::PlanningTask task(domain);
  auto planner = o.planner.make(task);

  agent::LoopSettings settings;
  settings.trial = o.motion.trialSettings(o.motion_planner, false);
  if (!o.html.empty())
    settings.trial.execution.record_every = view::kPageFrameSteps;
  settings.max_steps = o.max_steps;
  settings.seed = o.seed;
  if (o.time_limit > 0)
    settings.budget.seconds = o.time_limit;
  const std::map<std::string, std::string> tuned = agent::parseTunedOptions(o.tuned);
  std::vector<agent::FolderPrimitive> folder =
      agent::loadPrimitiveFolder(o.primitives, tuned, domain.symbols);
  // what the run reads, which --experience must not replace
  std::vector<std::string> inputs = agent::primitiveInputFiles(folder, tuned);
  inputs.insert(inputs.end(), loaded.files.begin(), loaded.files.end());
  inputs.insert(inputs.end(), {o.world, world.robot_file});
  std::vector<motion::MotionPrimitive> primitives;
  for (agent::FolderPrimitive& p : folder)
    primitives.push_back(std::move(p.primitive));
  const agent::ActionPrimitives actions(std::move(primitives), domain);
  agent::checkLoopInputs(domain, actions, world, settings);  // before anything is printed
  for (const std::string& out : {o.experience, o.html})
    if (!out.empty()) {
      util::checkWritable(out);
      util::checkNotAnInput(out, inputs);
    }
  if (!o.trajectories.empty())
    util::checkWritable(trajectoryFiles(o.trajectories, o.trials).back(), true);
  if (!o.scenes.empty())
    util::checkWritable(o.scenes + "/trial-01-step-1.yaml", true);
  checkCheckpointOptions(o, inputs);
  const std::string key =
      o.checkpoint.empty() ? "" : agent::loopTrialsKey(*planner, settings, o.noise, inputs);
  std::vector<agent::CheckpointedTrial> kept;  // the trials ended so far, as the checkpoint has
  if (o.resume)
    kept = agent::resumedLoopTrials(o.checkpoint, key, domain, settings,
                                    static_cast<std::size_t>(o.trials));
  if (!o.checkpoint.empty())
    util::installStopHandlers();  // SIGINT, SIGTERM: stop after the next trial's checkpoint
  // each trial's JSON is made where it ran, from the whole trial, and kept beside it
  const agent::LoopTrialServer server(
      [&] { return o.planner.make(task, false); }, domain, actions, world, settings, o.noise,
      [&](const agent::LoopTrial& t) {
        return o.json || !o.checkpoint.empty() ? trialJson(t, domain).dump() : std::string();
      });
  // under mpirun the worker ranks serve the trials here and return when rank 0 is done
  const std::unique_ptr<util::TrialExecutor> executor = util::makeTrialExecutor(
      o.threads, [&server](const std::string& trial) { return server.serve(trial); });
  if (!executor)
    return kSolved;  // rank 0 prints and writes (docs/cluster.md)

  if (!o.json) {
    std::printf("nidplan run %s: world %s, planner %s, motion %s, seed %llu\n",
                o.input.describe().c_str(), o.world.c_str(), planner->name().c_str(),
                o.motion_planner.c_str(), static_cast<unsigned long long>(o.seed));
    for (const motion::MotionPrimitive& p : actions.all())
      std::printf("  %-16s %s\n", p.action().c_str(), p.file().c_str());
  }
  const bool progress = isatty(STDERR_FILENO) != 0 && (o.json || o.trials > 1);
  const bool detailed = !o.json && o.trials == 1;  // one run: every step; more: a line each
  std::vector<nlohmann::json> trial_json;          // each trial as --json prints it
  // After each trial, in trial order: its JSON, and with --checkpoint the trials so far (a
  // resumed one is in the checkpoint already), then the stop a signal asked for.
  auto keepTrial = [&](const agent::CheckpointedTrial& c, int k) {
    const bool restored = static_cast<std::size_t>(k) < kept.size();
    if (o.json || !o.checkpoint.empty())
      trial_json.push_back(nlohmann::json::parse(c.extra));
    if (o.checkpoint.empty() || restored)
      return;
    kept.push_back(c);
    agent::writeLoopCheckpoint(o.checkpoint, key, kept, domain);
    util::stopIfAsked(o.checkpoint + " holds " + std::to_string(kept.size()) + " of " +
                      std::to_string(o.trials) +
                      " trials: the same command with --resume continues it");
  };
  auto printTrial = [&](const agent::CheckpointedTrial& c, int k) {
    keepTrial(c, k);
    const agent::LoopTrial& t = c.trial;
    if (progress)
      std::fprintf(stderr, "\rtrial %d/%d ", k + 1, o.trials);
    if (o.json)
      return;
    const agent::LoopResult& r = t.result;
    if (detailed) {
      std::printf("\nobserved start: %s\n", stateText(r.start, domain).c_str());
      if (r.start_difference != "<no-change>")
        std::printf("  (the state file's start differs by: %s)\n", r.start_difference.c_str());
      if (!r.unmapped_objects.empty()) {
        std::printf("  not in the domain, physics only:");
        for (const std::string& n : r.unmapped_objects)
          std::printf(" %s", n.c_str());
        std::printf("\n");
      }
      std::printf("final state:    %s\n", stateText(r.final_state, domain).c_str());
    } else {
      std::string sequence;
      for (const agent::LoopStep& s : r.steps)
        sequence += " " + s.action_text + (s.succeeded() ? "" : "!");
      std::printf("trial %d: %s after %zu actions:%s\n", k + 1, agent::toString(r.status),
                  r.steps.size(), sequence.c_str());
    }
    std::size_t as_promised = 0;
    double decide = 0, plan = 0, physics = 0;
    for (const agent::LoopStep& s : r.steps) {
      as_promised += s.succeeded();
      decide += s.decision_seconds;
      plan += s.plan.seconds;
      physics += s.physics_seconds;
    }
    if (detailed)
      std::printf(
          "%s after %zu actions (%zu with the desired outcome)%s%s; %.2f s deciding, "
          "%.2f s planning motions, %.2f s physics\n",
          agent::toString(r.status), r.steps.size(), as_promised, r.reason.empty() ? "" : ": ",
          r.reason.c_str(), decide, plan, physics);
    std::fflush(stdout);
  };
  std::size_t printed = 0;  // one trial, for people: every step as it ends
  auto printOneStep = [&](const agent::LoopStep& step) {
    if (!detailed)
      return;
    if (printed++ == 0)
      printStepHeader();
    printStep(step, printed);
    std::fflush(stdout);
  };
  // one trial's steps and the page's motions need the whole trial: it runs here
  const agent::LoopTrialsReport report{printTrial, detailed || !o.html.empty(), printOneStep};
  const std::vector<agent::LoopTrial> trials =
      agent::runLoopTrials(*executor, server, o.trials, report, kept);
  if (progress)
    std::fprintf(stderr, "\r%20s\r", "");
  const agent::LoopTrialsSummary summary = agent::summarize(trials, domain);
  if (!o.experience.empty()) {
    std::vector<relational::io::Experience> experiences;
    for (std::size_t k = 0; k < trials.size(); ++k)
      for (std::size_t i = 0; i < trials[k].result.steps.size(); ++i) {
        const agent::LoopStep& s = trials[k].result.steps[i];
        experiences.push_back({s.before, s.action, s.after,
                               "trial " + std::to_string(k + 1) + ", step " +
                                   std::to_string(i + 1) + ": " + s.observed_change});
      }
    util::writeFileAtomically(o.experience, relational::io::writeExperiences(
                                                experiences, domain.symbols, domain.objects));
  }
  if (!o.trajectories.empty())
    writeTrajectories(o.trajectories, trials, domain);
  if (!o.scenes.empty())
    writeScenes(o.scenes, trials, !o.json);
  if (!o.html.empty()) {
    view::LoopPageInput page;
    page.title = "nidplan run " + o.input.describe() + " in " + o.world +
                 (trials.size() > 1 ? " (trial 1)" : "");
    page.trial = &trials.front();
    page.domain = &domain;
    util::writeFileAtomically(o.html, view::loopPage(page));
    if (!o.json)
      std::printf("wrote the page of the loop %s\n", o.html.c_str());
  }
  if (o.json) {
    std::cout << toJson(trial_json, summary, *planner, o).dump(2) << "\n";
  } else if (!detailed) {
    std::printf("\n%8s %8s %13s   (noise %g m)\n", "trials", "goal", "mean actions", o.noise);
    std::printf("%8d %7.1f%% %13.2f\n", summary.trials, 100.0 * summary.goals / summary.trials,
                summary.mean_actions);
    printCalibration(summary);
  }
  std::fflush(stdout);
  if (!o.checkpoint.empty())  // the outputs are written: nothing is left to resume
    std::filesystem::remove(o.checkpoint);
  return summary.goals == summary.trials ? kSolved : kNotSolved;
}

}  // namespace

Subcommand addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "The integrated loop: plan symbolically, execute primitives in physics, replan");
  o->input.addTo(sub);
  sub->add_option("--world", o->world, "the scene the robot acts in (scenario YAML)")->required();
  sub->add_option("--primitives", o->primitives, "folder of primitive files")->required();
  sub->add_option("--tuned", o->tuned,
                  "use tuned precisions for an action: ACTION=PRECISIONS_FILE");
  o->planner.addTo(sub);
  sub->add_option("--motion-planner", o->motion_planner, "motion planner: aico, ompl or aico+ompl")
      ->capture_default_str();
  o->motion.addTo(sub);
  sub->add_option("--time-limit", o->time_limit, "seconds per decision (default: no limit)")
      ->check(kPositive);
  sub->add_option("--max-steps", o->max_steps, "actions before the run counts as failed")
      ->capture_default_str()
      ->check(kNonNegative);
  sub->add_option("--trials", o->trials, "loops to run, each on its own copy of the world")
      ->capture_default_str()
      ->check(kPositive);
  addNoiseLevelOption(sub, &o->noise,
                      "uniform noise on the objects' x and y in each trial's world");
  addSeedOption(sub, &o->seed,
                "random seed; trial k seeds its world, planner and OMPL from (seed, k)");
  addThreadsOption(sub, &o->threads,
                   "trials run at once (0: one per core); the outputs are the same for any number");
  sub->add_flag("--json", o->json, "print every step and the summary as JSON");
  sub->add_option("--experience", o->experience,
                  "write the observed (state, action, next state) triples to FILE, for rule "
                  "learning");
  sub->add_option("--trajectories", o->trajectories,
                  "write each trial into folder DIR as a trajectory in libPRADA's form "
                  "(trial-01.dat, ...; objects numbered, objects.dat naming them), for "
                  "libPRADA's learner or nidplan learn");
  sub->add_option("--scenes", o->scenes,
                  "write each step's scene, as the primitive met it, into folder DIR as a "
                  "scenario of that primitive (trial-01-step-1-ACTION.yaml, ...), for tune and "
                  "export-rules --scenarios");
  sub->add_option("--html", o->html,
                  "write FILE: a page that shows the first trial's actions in 3D, one after "
                  "another, each with its observed change and rule outcome (docs/viewer.md)");
  sub->add_option("--checkpoint", o->checkpoint,
                  "after each trial, write the trials ended so far to FILE (atomically; removed "
                  "once the outputs are written); SIGINT and SIGTERM stop the run there (exit "
                  "4); not with --html");
  sub->add_flag("--resume", o->resume,
                "continue an interrupted run from its --checkpoint FILE: its trials are not run "
                "again, and the outputs end as an uninterrupted run's");
  return {sub, [o] { return run(*o); }};
}

}  // namespace nidplan::cli
