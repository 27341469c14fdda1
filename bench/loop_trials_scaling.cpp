// `nidplan run --trials N` (the integrated loop's trials, docs/cluster.md) timed side by side in
// one process with one thread, on `mpirun -np 2` with one thread a rank, and in one process
// with two threads, each repeat the three one after another, so that a machine's load weighs
// on all three alike; and whether all three printed and wrote the same (stdout, experience).
//
//   build/bench/loop_trials_scaling [--trials N] [--repeats N] [--out DIR]
//   (writes loop_trials_scaling_N.md and .csv)

#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench_command.h"
#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"

using namespace nidplan;

namespace {

namespace fs = std::filesystem;

const std::string kSource = NIDPLAN_SOURCE_DIR;

struct Options {
  int trials = 8;
  int repeats = 2;
  std::string out = kSource + "/bench/results";
};

// The run's arguments, from the repository's root.
std::string runArguments(int trials) {
  return "run domains/robot_table --world primitives/worlds/robot_table.yaml "
         "--primitives primitives --reward domains/robot_table/reward-stack.dat --trials " +
         std::to_string(trials) + " --noise 0.02";
}

struct Layout {
  const char* name;
  std::string launcher, threads;
  std::vector<double> seconds, cpu;  // wall; user and system of the run and its children
};

// The CPU seconds (user and system) of the children waited for so far: mpirun's ranks are its
// children, so a run's CPU is the difference around it.
double childrenCpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double loadAverage() {
  double load = -1.0;
  std::sscanf(bench::readOrEmpty("/proc/loadavg").c_str(), "%lf", &load);
  return load;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"nidplan run --trials N in one process, on mpirun -np 2 and with --threads 2",
               "loop_trials_scaling"};
  app.add_option("--trials", o.trials, "trials of the loop")->check(cli::kPositive);
  app.add_option("--repeats", o.repeats, "repeats of the three runs")->check(cli::kPositive);
  app.add_option("--out", o.out, "results folder");
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;

  const fs::path dir = fs::temp_directory_path() / "nidplan-loop-trials-scaling";
  fs::create_directories(dir);
  const std::string mpirun = std::string(NIDPLAN_MPIRUN) + " --allow-run-as-root -np 2 ";
  std::vector<Layout> layouts = {{"one process, `--threads 1`", "", "1", {}, {}},
                                 {"`mpirun -np 2`, `--threads 1`", mpirun, "1", {}, {}},
                                 {"one process, `--threads 2`", "", "2", {}, {}}};
  const double load_before = loadAverage();
  bool same = true;
  std::string reference;
  for (int r = 0; r < o.repeats; ++r)
    for (Layout& l : layouts) {
      const std::string out = (dir / "stdout.txt").string(),
                        experience = (dir / "exp.dat").string();
      const std::string run = l.launcher + NIDPLAN_BINARY + " " + runArguments(o.trials) +
                              " --threads " + l.threads + " --experience " + experience + " >" +
                              out + " 2>/dev/null";
      const double cpu = childrenCpu();
      const auto [seconds, code] = bench::timed("cd " + kSource + " && " + run);
      if (code != 0 && code != 1) {
        std::fprintf(stderr, "loop_trials_scaling: %s exited %d\n", run.c_str(), code);
        return 1;
      }
      l.seconds.push_back(seconds);
      l.cpu.push_back(childrenCpu() - cpu);
      const std::string outputs = bench::readOrEmpty(out) + bench::readOrEmpty(experience);
      if (reference.empty())
        reference = outputs;
      same = same && outputs == reference;
      std::fprintf(stderr, "%s: %.2f s, %.2f CPU s\n", l.name, seconds, l.cpu.back());
    }
  const double one = bench::median(layouts[0].seconds);
  char head[400];
  std::snprintf(
      head, sizeof head,
      "`nidplan %s`, %d repeat%s (the median), load average %.2f before and %.2f after on %u "
      "cores; %s.\n\n",
      runArguments(o.trials).c_str(), o.repeats, o.repeats == 1 ? "" : "s", load_before,
      loadAverage(), std::thread::hardware_concurrency(),
      same ? "every run printed and wrote the same" : "THE RUNS' OUTPUTS DIFFER");
  std::string md = std::string("# run --trials side by side\n\n") + head +
                   "| layout | wall seconds | speed-up | CPU seconds |\n|---|---|---|---|\n";
  std::string csv = "layout,repeat,seconds,cpu_seconds\n";
  for (const Layout& l : layouts) {
    const double m = bench::median(l.seconds);
    char row[200];
    std::snprintf(row, sizeof row, "| %s | %.2f | %.2f | %.2f |\n", l.name, m, one / m,
                  bench::median(l.cpu));
    md += row;
    for (std::size_t r = 0; r < l.seconds.size(); ++r)
      csv += "\"" + std::string(l.name) + "\"," + std::to_string(r + 1) + "," +
             std::to_string(l.seconds[r]) + "," + std::to_string(l.cpu[r]) + "\n";
  }
  std::fputs(md.c_str(), stdout);
  fs::remove_all(dir);
  const std::string name = "loop_trials_scaling_" + std::to_string(o.trials);
  if (!bench::writeResults("loop_trials_scaling", o.out,
                           {{name + ".md", md}, {name + ".csv", csv}}))
    return 1;
  return same ? 0 : 1;
}
