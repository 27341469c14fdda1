// Whether each grasp scenario admits a grasp at all (docs/tuning.md, "Which grasp scenarios
// admit a grasp"): grasp poses sampled around the target cylinder, each solved by inverse
// kinematics, checked for collisions, reached by the OMPL fallback and executed in Bullet with
// the grasp test (sim::searchGraspPoses); beside it the primitive itself with the expert's, the
// given and random precisions in the tuner's box (tuning::sweepPrecisions), planned with the
// deployed planner, aico+ompl. Prints per scenario how many poses pass each stage, the stage
// where most stop and why, the poses that succeed, and how the precision vectors' trials end.
//
//   build/bench/grasp_feasibility [--primitive FILE] [--scenarios FILE...] [--azimuths N]
//       [--heights N] [--height M] [--precisions FILE...] [--random N] [--seed S]
//       [--threads N] [--out DIR]

#include "nidplan/sim/grasp_feasibility.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "nidplan/motion/motion_report.h"
#include "nidplan/tuning/precision_sweep.h"
#include "nidplan/util/error.h"

using namespace nidplan;

namespace {

struct Options {
  std::string primitive = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/grasp_cylinder.yaml";
  std::vector<std::string> scenarios;  // empty: the primitive's own
  std::vector<std::string> precisions = {std::string(NIDPLAN_SOURCE_DIR) +
                                         "/primitives/grasp_cylinder.tuned-by-hand.yaml"};
  int random = 100;
  sim::GraspPoseSettings poses;
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
};

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// One scenario's stage counts as a table row, and its poses as CSV rows.
std::string stageRow(const std::string& scenario, const sim::GraspFeasibility& f) {
  std::string row = "| " + scenario + " | " + f.target;
  for (int n : f.counts())
    row += " | " + std::to_string(n);
  return row + " |\n";
}

std::string poseRows(const std::string& scenario, const sim::GraspFeasibility& f) {
  std::string rows;
  char line[640];
  for (const sim::GraspPoseResult& p : f.poses) {
    std::string why = p.why;
    for (char& c : why)
      if (c == ',' || c == '"')
        c = ';';
    std::snprintf(line, sizeof line, "%s,%.1f,%.3f,%s,%d,%d,%s\n", scenario.c_str(),
                  p.azimuth * 180.0 / 3.14159265358979323846, p.height, toString(p.stage),
                  p.pregrasp_free ? 1 : 0, p.g, why.c_str());
    rows += line;
  }
  return rows;
}

// The poses that reached the furthest stage, "azimuth 0 deg, height -0.02 m (g 1000)".
std::string bestPoses(const sim::GraspFeasibility& f) {
  sim::GraspStage top = sim::GraspStage::Sampled;
  for (const sim::GraspPoseResult& p : f.poses)
    top = std::max(top, p.stage);
  std::string text = std::string(toString(top)) + ":";
  int listed = 0;
  char item[96];
  for (const sim::GraspPoseResult& p : f.poses)
    if (p.stage == top && listed++ < 6) {
      std::snprintf(item, sizeof item, " %.0f deg %+.3f m (g %d);",
                    p.azimuth * 180.0 / 3.14159265358979323846, p.height, p.g);
      text += item;
    }
  return text;
}

std::string sweepRow(const tuning::SweepScenario& s) {
  std::string ends;
  for (const auto& [kind, n] : s.ends)
    ends += (ends.empty() ? "" : "; ") + std::to_string(n) + " " + kind;
  std::string by;
  for (std::size_t i = 0; i < s.solved_by.size() && i < 4; ++i)
    by += (by.empty() ? "" : ", ") + s.solved_by[i];
  if (s.solved_by.size() > 4)
    by += ", ...";
  return "| " + s.scenario + " | " + std::to_string(s.successes) + " / " + std::to_string(s.runs) +
         " | " + by + " | " + std::to_string(s.best_g) + " | " + ends + " |\n";
}

int run(const Options& o) {
  motion::MotionPrimitive primitive = motion::MotionPrimitive::fromFile(o.primitive);
  sim::TrialSettings trial;
  trial.planner = "aico+ompl";  // the planner the system runs with
  const std::vector<std::string> paths =
      o.scenarios.empty() ? primitive.scenarioFiles() : tuning::expandScenarioPaths(o.scenarios);
  const tuning::TrialContext context = tuning::TrialContext::load(primitive, paths, "", trial);

  std::string md = "## Grasp poses\n\n| scenario | target";
  for (int s = 0; s < sim::kGraspStages; ++s)
    md += std::string(" | ") + toString(static_cast<sim::GraspStage>(s));
  md += " |\n|---|---";
  for (int s = 0; s < sim::kGraspStages; ++s)
    md += "|---";
  md += "|\n";
  std::string why, csv = "scenario,azimuth_deg,height_m,stage,pregrasp_free,g,why\n";
  for (const motion::Scene& scene : context.scenes) {
    const std::string name = fileName(scene.file);
    std::fprintf(stderr, "poses in %s\n", name.c_str());
    const sim::GraspFeasibility f = sim::searchGraspPoses(
        primitive, scene, primitive.defaultBindings(scene), context.domain, trial, o.poses);
    md += stageRow(name, f);
    csv += poseRows(name, f);
    why += "- " + name + ": " + f.mainStop() + "; furthest, " + bestPoses(f) + "\n";
  }
  md += "\n" + why;

  std::vector<tuning::PrecisionVector> vectors = {{"expert", {}}};
  for (const std::string& file : o.precisions) {
    motion::MotionPrimitive tuned = primitive;
    motion::applyPrecisionsFile(tuned, file);
    tuning::PrecisionVector v{fileName(file), {}};
    for (const util::Parameter& p : tuned.tunables())
      v.values[p.name] = p.value();
    vectors.push_back(v);
  }
  for (tuning::PrecisionVector& v : tuning::randomPrecisions(primitive, o.random, o.poses.seed))
    vectors.push_back(std::move(v));
  std::fprintf(stderr, "%zu precision vectors on %zu scenarios\n", vectors.size(),
               context.scenes.size());
  md +=
      "\n## Precision vectors (aico+ompl)\n\n| scenario | succeed | by | longest g | ends |\n"
      "|---|---|---|---|---|\n";
  for (const tuning::SweepScenario& s :
       tuning::sweepPrecisions(context, primitive, vectors, o.poses.seed, o.poses.threads))
    md += sweepRow(s);

  char notes[512];
  std::snprintf(notes, sizeof notes,
                "\n%d azimuths x %d heights in [-%.3f, %.3f] m per scenario, OMPL budget %d "
                "checks, seed %llu; precision vectors: the expert's, %zu given, %d random in "
                "the tuner's box.\n",
                o.poses.azimuths, o.poses.heights, o.poses.height, o.poses.height,
                trial.ompl.checks, static_cast<unsigned long long>(o.poses.seed),
                o.precisions.size(), o.random);
  md += notes;
  std::printf("%s", md.c_str());
  return bench::writeResults("grasp_feasibility", o.out,
                             {{"grasp_feasibility.md", md}, {"grasp_feasibility.csv", csv}})
             ? 0
             : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.poses.threads = 0;
  CLI::App app{"Whether each grasp scenario admits a grasp: poses and precisions",
               "grasp_feasibility"};
  app.add_option("--primitive", o.primitive, "the grasp primitive")->capture_default_str();
  app.add_option("--scenarios", o.scenarios,
                 "scenario files or folders (default: the primitive's)");
  app.add_option("--azimuths", o.poses.azimuths, "approach directions around the cylinder")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--first-azimuth", o.poses.first_azimuth, "the first approach direction (rad)")
      ->capture_default_str();
  app.add_option("--heights", o.poses.heights, "grasp heights along the cylinder")
      ->capture_default_str()
      ->check(cli::kPositive);
  app.add_option("--height", o.poses.height, "largest height from the centre (m)")
      ->capture_default_str()
      ->check(cli::kNonNegative);
  app.add_option("--precisions", o.precisions, "precision files tried beside the expert's")
      ->capture_default_str();
  app.add_option("--random", o.random, "random precision vectors in the tuner's box")
      ->capture_default_str()
      ->check(cli::kNonNegative);
  app.add_option("--seed", o.poses.seed, "seed of the poses, the paths and the vectors")
      ->capture_default_str();
  cli::addThreadsOption(&app, &o.poses.threads, "threads (0: all cores)");
  app.add_option("--out", o.out, "folder of grasp_feasibility{.md,.csv}")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  try {
    return run(o);
  } catch (const util::InputError& e) {  // a bad file, with its place: nothing written
    std::fprintf(stderr, "grasp_feasibility: %s\n", e.what());
    return bench::kBadOptions;
  } catch (const util::IoError& e) {  // a missing file
    std::fprintf(stderr, "grasp_feasibility: %s\n", e.what());
    return bench::kBadOptions;
  }
}
