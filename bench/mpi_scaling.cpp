// Tuning across the ranks of mpirun (docs/cluster.md). This program measures, on this machine:
// the time of one scenario run of each chapter V primitive (its distribution, CPU seconds of
// one core), the round trip of one trial through the MPI executor (rank 0 to a worker and
// back, with rank 0's CPU time per trial), the search's own time per generation (CMA-ES, the
// checkpoint), and the wall time of one tuning trial (`nidplan tune` on the grasp) in one
// process and on 2 ranks, side by side. From the first three it models a full chapter V tuning
// (3 primitives x CMA and MC x 10 restarts x 2000 evaluations x 6 scenarios) on 16 to 1024
// cores: each generation's trials list-scheduled on the cores, fed by rank 0 one trial at a
// time, the next generation after the last trial of this one.
//
//   build/bench/mpi_scaling [--candidates N] [--evaluations N] [--repeats N] [--out DIR]
//   (it starts `mpirun -np 2 mpi_scaling --round-trip` itself for the round trip)
//   build/bench/mpi_scaling --model-from bench/results/mpi_scaling.csv [--ran-fraction F]
//   (the model again from an earlier run's measurements, measuring nothing)

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "bench_command.h"
#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_trials.h"
#include "nidplan/tuning/primitive_tuning.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/random.h"
#include "nidplan/util/stopwatch.h"
#include "nidplan/util/svg_plot.h"
#include "nidplan/util/trial_executor.h"

using namespace nidplan;

namespace {

namespace fs = std::filesystem;
using bench::readOrEmpty;
using bench::timed;

const std::string kSource = NIDPLAN_SOURCE_DIR;
const char* const kPrimitives[] = {"grasp_cylinder", "place_cylinder", "homing"};

struct Options {
  int candidates = 4;            // per primitive, uniform in the box, besides the expert
  std::size_t evaluations = 81;  // of the timed tuning trial
  std::size_t restarts = 1;      // of the timed tuning trial
  std::size_t restarts_at_once = 1;
  int repeats = 2;
  int round_trips = 2000;
  bool round_trip = false;     // this process is a rank of the round trip's mpirun
  std::string model_from;      // a results CSV whose measurements the model is made from again
  double ran_fraction = -1.0;  // with model_from, where its CSV has no capping row
  std::string out = kSource + "/bench/results";
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

// Scenario runs of a primitive: the expert and `candidates` candidates uniform in the box on
// each scenario, as the tuning runs them (AICO alone, physics), one core each: CPU seconds.
std::vector<double> trialSeconds(const std::string& name, int candidates) {
  const motion::MotionPrimitive base =
      motion::MotionPrimitive::fromFile(kSource + "/primitives/" + name + ".yaml");
  const tuning::TrialContext context =
      tuning::TrialContext::load(base, base.scenarioFiles(), "", sim::TrialSettings{});
  const tuning::SearchBox box = tuning::searchBox(base.tunables());
  util::Rng rng(11);
  std::vector<double> out;
  for (int c = 0; c <= candidates; ++c) {
    Eigen::VectorXd y = tuning::currentY(base);
    for (Eigen::Index i = 0; c > 0 && i < y.size(); ++i)
      y[i] = rng.uniform(box.lower[i], box.upper[i]);
    const motion::MotionPrimitive p = tuning::withPrecisions(base, y);
    for (std::size_t k = 0; k < context.scenes.size(); ++k) {
      const double t0 = bench::threadSeconds();
      (void)tuning::runScenario(context, p, k, 0.0, 0, rng.next());
      out.push_back(bench::threadSeconds() - t0);
    }
  }
  return out;
}

// The search's own time per generation: tune() with trials that cost nothing, lambda 40, six
// scenarios, a checkpoint after every generation.
double generationSeconds() {
  tuning::TuningSettings s;
  s.lambda = 40;
  s.evaluations = 2001;
  s.restarts = 1;
  s.scenarios = 6;
  s.threads = 1;
  s.checkpoint = (fs::temp_directory_path() / "nidplan-mpi-scaling-checkpoint.json").string();
  const tuning::SearchBox box{Eigen::VectorXd::Constant(4, -3.0),
                              Eigen::VectorXd::Constant(4, 9.0)};
  const tuning::ScenarioEvaluation free = [](const Eigen::VectorXd& y, std::size_t, std::uint64_t) {
    tuning::Measures m;
    m.d = 1e-3 * (1.0 + y.squaredNorm());
    m.s = 1.0;
    return m;
  };
  util::Stopwatch clock;
  (void)tuning::tune(free, box, s);
  const double seconds = clock.seconds() / 50.0;
  fs::remove(s.checkpoint);
  return seconds;
}

// Under mpirun -np 2: rank 0 holds its own thread with one trial, so that every other trial
// goes to rank 1 (32 threads) and back: first one at a time (the round trip), then from 32
// threads at once (how many trials a second rank 0's messenger passes, an upper bound on its
// cost per trial, as rank 1's side runs on the same cores). Prints the median and 90% round
// trip and the seconds per trial at full rate.
int roundTrip(const Options& o) {
  constexpr std::size_t kSenders = 32;
  std::atomic<bool> holding{false}, released{false}, flood{false};
  std::atomic<std::size_t> flooding{0};
  const std::string payload(120, 'x');  // about a candidate's trial: 4 precisions, indices
  auto executor = util::makeTrialExecutor(
      util::clusterRank() == 0 ? 1 : kSenders, [&](const std::string& trial) {
        if (trial == "hold") {
          holding = true;
          while (!released)
            std::this_thread::sleep_for(std::chrono::microseconds(100));
        }
        return trial;
      });
  if (!executor)
    return 0;  // rank 1 served
  if (util::clusterSize() != 2 || executor->size() < kSenders + 1) {
    std::fprintf(stderr, "mpi_scaling --round-trip: run it under mpirun -np 2\n");
    return 2;
  }
  std::vector<double> trips;
  double flood_seconds = 0.0;
  const int per_sender = std::max(1, o.round_trips / static_cast<int>(kSenders));
  executor->parallelFor(kSenders + 1, [&](std::size_t i) {
    if (i == 0) {
      executor->run("hold");
      return;
    }
    if (i > 1) {  // the flood: every sender at once
      while (!flood)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      for (int r = 0; r < per_sender; ++r)
        (void)executor->run(payload);
      ++flooding;
      return;
    }
    while (!holding)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    for (int w = 0; w < 50; ++w)
      (void)executor->run(payload);
    for (int r = 0; r < o.round_trips; ++r) {
      util::Stopwatch t;
      (void)executor->run(payload);
      trips.push_back(t.seconds());
    }
    util::Stopwatch all;
    flood = true;
    for (int r = 0; r < per_sender; ++r)
      (void)executor->run(payload);
    while (flooding < kSenders - 1)
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    flood_seconds = all.seconds() / static_cast<double>(per_sender * kSenders);
    released = true;
  });
  std::printf("%.6g %.6g %.6g\n", bench::median(trips), quantile(trips, 0.9), flood_seconds);
  return 0;
}

struct SpeedUp {
  std::vector<double> one, two, threads;  // wall seconds: 1 process, 2 ranks, 1 process 2 threads
  bool same = true;                       // the same files from all
  double ran_fraction = 1.0;              // scenario runs made / evaluations x scenarios
  std::string command;
};

// " --restarts R", and " --restarts-at-once K" unless one at a time.
std::string restartOptions(const Options& o) {
  return " --restarts " + std::to_string(o.restarts) +
         (o.restarts_at_once == 1 ? std::string()
                                  : " --restarts-at-once " + std::to_string(o.restarts_at_once));
}

// The tuning trial's command as the results give it.
std::string tuneCommand(const Options& o) {
  return "nidplan tune primitives/grasp_cylinder.yaml --scenarios primitives/scenarios/grasp_"
         "{1..6}.yaml --evaluations " +
         std::to_string(o.evaluations) + restartOptions(o) +
         " --lambda 40 --motion-planner aico --threads 1";
}

// The tuning trial: `nidplan tune` on the grasp, CMA(1+40), one restart, six scenarios.
SpeedUp speedUp(const Options& o) {
  const fs::path dir = fs::temp_directory_path() / "nidplan-mpi-scaling";
  fs::create_directories(dir);
  std::string scenarios;
  for (int k = 1; k <= 6; ++k)
    scenarios += " " + kSource + "/primitives/scenarios/grasp_" + std::to_string(k) + ".yaml";
  SpeedUp s;
  s.command = tuneCommand(o);
  const std::string tune = std::string(NIDPLAN_BINARY) + " tune " + kSource +
                           "/primitives/grasp_cylinder.yaml --scenarios" + scenarios +
                           " --evaluations " + std::to_string(o.evaluations) + restartOptions(o) +
                           " --lambda 40 --motion-planner aico --no-report --force";
  const std::string mpirun = std::string(NIDPLAN_MPIRUN) + " --allow-run-as-root -np 2 ";
  auto read = [](const fs::path& f) { return readOrEmpty(f.string()); };
  for (int r = 0; r < o.repeats; ++r) {
    const std::string err = (dir / "err.txt").string();
    const auto one =
        timed(tune + " --threads 1 --out " + (dir / "one").string() + " >/dev/null 2>" + err);
    const std::string counts = read(err);
    const auto two = timed(mpirun + tune + " --threads 1 --out " + (dir / "two").string() +
                           " >/dev/null 2>/dev/null");
    const auto threads = timed(tune + " --threads 2 --out " + (dir / "threads").string() +
                               " >/dev/null 2>/dev/null");
    if (one.second > 1 || two.second > 1 || threads.second > 1) {
      std::fprintf(stderr, "mpi_scaling: the tuning trial failed (exit %d, %d, %d)\n", one.second,
                   two.second, threads.second);
      std::exit(1);
    }
    s.one.push_back(one.first);
    s.two.push_back(two.first);
    s.threads.push_back(threads.first);
    for (const char* f : {"log-cma.csv", "checkpoint-cma.json", "summary.md", "precisions.yaml"})
      s.same = s.same && read(dir / "one" / f) == read(dir / "two" / f) &&
               read(dir / "one" / f) == read(dir / "threads" / f);
    const auto at = counts.find(" scenario runs");
    const auto from = counts.rfind("and ", at);
    if (at != std::string::npos && from != std::string::npos)
      s.ran_fraction = std::stod(counts.substr(from + 4, at - from - 4)) /
                       (static_cast<double>(o.evaluations * o.restarts) * 6.0);
  }
  fs::remove_all(dir);
  return s;
}

// ---- the model ----

struct Measured {
  std::vector<std::vector<double>> trials;  // CPU seconds per scenario run, by primitive
  double round_trip = 0.0, dispatch = 0.0;  // seconds: a trial's latency, rank 0's CPU for it
  double generation = 0.0;                  // the search's own seconds per generation
  double ran_fraction = 1.0;                // with capping
};

// The measurements of an earlier run, read back from its results CSV (what main writes): the
// model made again from them without measuring, e.g. on a loaded machine from an idle one's.
bool readMeasurements(const std::string& file, Measured& m, SpeedUp& s, double& trip_p90) {
  std::istringstream in(readOrEmpty(file));
  std::string line;
  bool trip = false, generation = false;
  m.trials.assign(std::size(kPrimitives), {});
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');)
      f.push_back(cell);
    if (f.size() < 4 || f[0] == "model" || f[0] == "kind")
      continue;
    auto value = [&](std::size_t i) {
      return i < f.size() && !f[i].empty() ? std::stod(f[i]) : 0.0;
    };
    if (f[0] == "trial") {
      for (std::size_t p = 0; p < std::size(kPrimitives); ++p)
        if (f[1] == kPrimitives[p])
          m.trials[p].push_back(value(3));
    } else if (f[0] == "round_trip") {
      m.round_trip = value(3);
      trip_p90 = value(4);
      m.dispatch = value(5);
      trip = true;
    } else if (f[0] == "generation") {
      m.generation = value(3);
      generation = true;
    } else if (f[0] == "speedup") {
      s.one = {value(3)};
      s.two = {value(4)};
      s.threads = {value(5)};
    } else if (f[0] == "capping") {
      s.ran_fraction = value(3);
    }
  }
  for (const auto& t : m.trials)
    if (t.empty())
      return false;
  return trip && generation && !s.one.empty();
}

using Generation = std::vector<std::vector<double>>;  // its candidates' chains of runs

// Streams of generations (tuning restarts) on `cores` cores fed by one rank 0 that spends
// `dispatch` seconds on each trial, list-scheduled: a trial starts on the first free core once
// it is ready (the candidate's run before it ended, with capping), takes its time and the round
// trip; a stream's next generation is ready the search's own time after its last trial. The
// wall seconds until every stream has ended.
double streamsTime(const std::vector<std::vector<Generation>>& streams, std::size_t cores,
                   const Measured& m) {
  using Ready = std::tuple<double, std::size_t, std::size_t, std::size_t>;  // stream, chain, k
  std::priority_queue<Ready, std::vector<Ready>, std::greater<>> ready;
  std::vector<std::size_t> generation(streams.size(), 0), left(streams.size(), 0);
  std::vector<double> last(streams.size(), 0.0);
  auto begin = [&](std::size_t s, double at) {
    const Generation& g = streams[s][generation[s]];
    left[s] = g.size();
    for (std::size_t c = 0; c < g.size(); ++c)
      ready.emplace(at, s, c, 0);
  };
  for (std::size_t s = 0; s < streams.size(); ++s)
    begin(s, 0.0);
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (std::size_t i = 0; i < cores; ++i)
    free_at.push(0.0);
  double dispatcher = 0.0, end = 0.0;
  while (!ready.empty()) {
    const auto [at, s, c, k] = ready.top();
    ready.pop();
    const double core = free_at.top();
    free_at.pop();
    const double start = std::max({at, core, dispatcher});
    dispatcher = start + m.dispatch;
    const std::vector<double>& chain = streams[s][generation[s]][c];
    const double done = start + m.dispatch + m.round_trip + chain[k];
    free_at.push(done);
    if (k + 1 < chain.size()) {
      ready.emplace(done, s, c, k + 1);
      continue;
    }
    last[s] = std::max(last[s], done);
    if (--left[s] > 0)
      continue;
    const double next = last[s] + m.generation;
    end = std::max(end, next);
    if (++generation[s] < streams[s].size())
      begin(s, next);
  }
  return end;
}

// A generation's candidates drawn from a primitive's measured runs. With capping, a candidate
// runs all six scenarios with probability p, else it is capped after 1 to 5 (uniform): p is
// chosen so that the runs made are the measured fraction of all (p = 2f - 1).
Generation drawGeneration(const std::vector<double>& runs, bool capping, double ran_fraction,
                          util::Rng& rng) {
  const double whole = std::clamp(2.0 * ran_fraction - 1.0, 0.0, 1.0);
  std::vector<std::vector<double>> chains;
  for (int c = 0; c < 40; ++c) {
    std::size_t length = 6;
    if (capping && rng.uniform(0.0, 1.0) >= whole)
      length = 1 + static_cast<std::size_t>(rng.uniform(0.0, 5.0));
    std::vector<double> chain;
    for (std::size_t k = 0; k < std::min<std::size_t>(length, 6); ++k)
      chain.push_back(
          runs[static_cast<std::size_t>(rng.uniform(0.0, 1.0) * runs.size()) % runs.size()]);
    if (capping)
      chains.push_back(chain);
    else
      for (double t : chain)
        chains.push_back({t});  // all at once
  }
  return chains;
}

struct ModelRow {
  std::string layout;
  std::size_t cores = 0;
  double hours = 0.0, efficiency = 0.0, rank0_load = 0.0;
};

enum class Layout { OneAfterAnother, RestartsAtOnce, SideBySide, SideBySideRestartsAtOnce };

// The cores of runs side by side in proportion to their work, at least one each, that add up
// to `cores` (largest remainders): shares rounded one by one may add up to more cores than
// there are, which made efficiencies above 100%.
std::vector<std::size_t> coreShares(const std::vector<double>& work, std::size_t cores) {
  const double all = std::accumulate(work.begin(), work.end(), 0.0);
  const std::size_t spare = cores - std::min(cores, work.size());  // beyond one each
  std::vector<std::size_t> share(work.size(), 1);
  std::vector<std::pair<double, std::size_t>> remainder;
  std::size_t given = 0;
  for (std::size_t r = 0; r < work.size(); ++r) {
    const double exact = static_cast<double>(spare) * work[r] / all;
    share[r] += static_cast<std::size_t>(exact);
    given += static_cast<std::size_t>(exact);
    remainder.emplace_back(exact - std::floor(exact), r);
  }
  std::sort(remainder.rbegin(), remainder.rend());
  for (std::size_t i = 0; given < spare; ++i, ++given)
    ++share[remainder[i].second];
  return share;
}

// The full chapter V tuning: 3 primitives x 2 optimizers, each 10 restarts x 50 generations.
// One after another: each run on all the cores, its restarts one after another, or at once
// (`tune --restarts-at-once 0`: the ten restarts' generations in flight together). Side by
// side: the six runs at once, each its own mpirun on a share of the cores in proportion to its
// work, its restarts one after another or at once.
ModelRow model(const Measured& m, std::size_t cores, bool capping, Layout layout) {
  util::Rng rng(5);
  std::vector<std::vector<std::vector<Generation>>> runs(6);  // run, restart, generation
  std::vector<double> work(6, 0.0);                           // one core's seconds
  std::vector<double> trials(6, 0.0), span(6, 0.0);           // per run
  double all = 0.0;
  for (std::size_t r = 0; r < 6; ++r) {
    runs[r].resize(10);
    for (auto& restart : runs[r])
      for (int g = 0; g < 50; ++g) {
        restart.push_back(drawGeneration(m.trials[r / 2], capping, m.ran_fraction, rng));
        for (const auto& chain : restart.back()) {
          work[r] += std::accumulate(chain.begin(), chain.end(), 0.0);
          trials[r] += static_cast<double>(chain.size());
        }
        work[r] += m.generation;
      }
    all += work[r];
  }
  double wall = 0.0, rank0 = 0.0;
  const std::vector<std::size_t> shares = coreShares(work, cores);
  for (std::size_t r = 0; r < 6; ++r) {
    const bool in_turn = layout == Layout::OneAfterAnother || layout == Layout::RestartsAtOnce;
    const std::size_t share = in_turn ? cores : shares[r];
    if (layout == Layout::RestartsAtOnce || layout == Layout::SideBySideRestartsAtOnce)
      span[r] = streamsTime(runs[r], share, m);
    else
      for (const auto& restart : runs[r])
        span[r] += streamsTime({restart}, share, m);
    wall = in_turn ? wall + span[r] : std::max(wall, span[r]);
    rank0 = std::max(rank0, trials[r] * m.dispatch / span[r]);
  }
  ModelRow row;
  row.layout =
      std::string(layout == Layout::OneAfterAnother  ? "one run after another"
                  : layout == Layout::RestartsAtOnce ? "one run after another, restarts at once"
                  : layout == Layout::SideBySide     ? "the six runs side by side"
                                                     : "side by side, restarts at once") +
      (capping ? ", capping" : ", every run");
  row.cores = cores;
  row.hours = wall / 3600.0;
  row.efficiency = all / (static_cast<double>(cores) * wall);
  row.rank0_load = rank0;  // the busiest rank 0's messenger: its share of its run's time
  return row;
}

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Tuning across MPI ranks: trial times, the round trip, 1 against 2 ranks, and a "
      "scaling model of chapter V on 16 to 1024 cores",
      "mpi_scaling"};
  app.add_option("--candidates", o.candidates, "candidates per primitive besides the expert")
      ->check(cli::kPositive);
  app.add_option("--evaluations", o.evaluations, "evaluations of the timed tuning trial")
      ->check(cli::kPositive);
  app.add_option("--restarts", o.restarts, "restarts of the timed tuning trial")
      ->check(cli::kPositive);
  app.add_option("--restarts-at-once", o.restarts_at_once,
                 "the timed tuning trial's --restarts-at-once (0: all)");
  app.add_option("--repeats", o.repeats, "repeats of the timed tuning trial")
      ->check(cli::kPositive);
  app.add_option("--round-trips", o.round_trips, "round trips timed")->check(cli::kPositive);
  app.add_flag("--round-trip", o.round_trip, "be a rank of the round trip (under mpirun -np 2)");
  app.add_option("--model-from", o.model_from,
                 "make the model again from the measurements of this results CSV, measuring "
                 "nothing");
  app.add_option("--ran-fraction", o.ran_fraction,
                 "with --model-from: the share of scenario runs capping ran, for a CSV without it")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--out", o.out, "results folder");
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  if (o.round_trip)
    return roundTrip(o);

  Measured m;
  SpeedUp s;
  double trip_p90 = 0.0;
  if (!o.model_from.empty()) {
    if (!readMeasurements(o.model_from, m, s, trip_p90)) {
      std::fprintf(stderr,
                   "mpi_scaling: %s holds no trial, round trip, generation and speed-up "
                   "rows\n",
                   o.model_from.c_str());
      return 1;
    }
    if (o.ran_fraction >= 0.0)
      s.ran_fraction = o.ran_fraction;
    s.command = tuneCommand(o);
  } else {
    for (const char* p : kPrimitives) {
      m.trials.push_back(trialSeconds(p, o.candidates));
      std::fprintf(stderr, "%s: %zu runs, median %.1f ms\n", p, m.trials.back().size(),
                   1e3 * bench::median(m.trials.back()));
    }
    m.generation = generationSeconds();
    const std::string self = fs::canonical("/proc/self/exe").string();
    const std::string trip_file = (fs::temp_directory_path() / "nidplan-mpi-trip.txt").string();
    const auto trip =
        timed(std::string(NIDPLAN_MPIRUN) + " --allow-run-as-root -np 2 " + self +
              " --round-trip --round-trips " + std::to_string(o.round_trips) + " >" + trip_file);
    if (trip.second != 0 || std::sscanf(readOrEmpty(trip_file).c_str(), "%lf %lf %lf",
                                        &m.round_trip, &trip_p90, &m.dispatch) != 3) {
      std::fprintf(stderr, "mpi_scaling: the round trip under mpirun failed\n");
      return 1;
    }
    fs::remove(trip_file);
    s = speedUp(o);
  }
  m.ran_fraction = s.ran_fraction;

  // the tables
  // the machine's load, measured: absolute times mean little on a loaded machine, the ratios
  // of one run side by side still do
  double load = -1.0;
  std::sscanf(readOrEmpty("/proc/loadavg").c_str(), "%lf", &load);
  char load_text[160];
  std::snprintf(load_text, sizeof load_text,
                "Load average over the last minute as the runs ended: %.2f on %u cores.\n\n", load,
                std::thread::hardware_concurrency());
  std::string md =
      o.model_from.empty()
          ? std::string(load_text)
          : "The measurements are those of " + o.model_from +
                ", read back, not measured again; the model is made from them now.\n\n";
  md += "One scenario run, CPU seconds of one core (the expert and " +
        std::to_string(o.candidates) +
        " candidates uniform in the box on each of 6 scenarios):\n\n"
        "| primitive | runs | min [ms] | 10% | median | 90% | max [ms] | max / min |\n"
        "|---|---|---|---|---|---|---|---|\n";
  std::string csv = "kind,primitive_or_layout,cores,value1,value2,value3\n";
  for (std::size_t p = 0; p < m.trials.size(); ++p) {
    const auto& t = m.trials[p];
    const double lo = quantile(t, 0.0), hi = quantile(t, 1.0);
    md += std::string("| ") + kPrimitives[p] + " | " + std::to_string(t.size()) + " | " +
          fmt("%.1f", 1e3 * lo) + " | " + fmt("%.1f", 1e3 * quantile(t, 0.1)) + " | " +
          fmt("%.1f", 1e3 * quantile(t, 0.5)) + " | " + fmt("%.1f", 1e3 * quantile(t, 0.9)) +
          " | " + fmt("%.1f", 1e3 * hi) + " | " + fmt("%.1f", hi / lo) + " |\n";
    for (double v : t)
      csv += std::string("trial,") + kPrimitives[p] + ",1," + fmt("%.6g", v) + ",,\n";
  }
  md += "\nOne trial through the MPI executor, rank 0 to rank 1 and back (" +
        std::to_string(o.round_trips) + " trials of 120 bytes): median " +
        fmt("%.0f", 1e6 * m.round_trip) + " us, 90% " + fmt("%.0f", 1e6 * trip_p90) +
        " us (rank 0 polls every 200 us while messages come, up to every 3.2 ms when none has); "
        "from 32 threads at once, one trial "
        "every " +
        fmt("%.0f", 1e6 * m.dispatch) +
        " us (rank 0's cost per trial in the model: an upper bound, rank 1 shares its cores). The "
        "search's own time per generation "
        "(CMA-ES, lambda 40, the checkpoint written): " +
        fmt("%.2f", 1e3 * m.generation) + " ms.\n\n";
  csv += "round_trip,,2," + fmt("%.6g", m.round_trip) + "," + fmt("%.6g", trip_p90) + "," +
         fmt("%.6g", m.dispatch) + "\n";
  csv += "generation,,1," + fmt("%.6g", m.generation) + ",,\n";
  const double one = bench::median(s.one), two = bench::median(s.two),
               threads = bench::median(s.threads);
  md += "One tuning trial, `" + s.command + "`" +
        (o.model_from.empty() ? " (medians of " + std::to_string(o.repeats) + ", run in turn)"
                              : " (as " + o.model_from + " has it)") +
        ":\n\n| run | wall [s] | speed-up |\n|---|---|---|\n"
        "| one process, 1 thread | " +
        fmt("%.1f", one) + " | 1.00 |\n| `mpirun -np 2`, 1 thread each | " + fmt("%.1f", two) +
        " | " + fmt("%.2f", one / two) + " |\n| one process, `--threads 2` | " +
        fmt("%.1f", threads) + " | " + fmt("%.2f", one / threads) + " |\n\n" +
        (!o.model_from.empty() ? std::string("As the earlier run measured them.")
         : s.same
             ? std::string(
                   "The log, checkpoint, summary and precisions of all three are the same bytes.")
             : std::string("THE FILES DIFFER between the runs.")) +
        " Capping ran " + fmt("%.0f", 100.0 * s.ran_fraction) +
        "% of the candidates' scenario runs.\n\n";
  csv += "speedup,tune,2," + fmt("%.6g", one) + "," + fmt("%.6g", two) + "," +
         fmt("%.6g", threads) + "\n";
  csv += "capping,tune,1," + fmt("%.6g", s.ran_fraction) + ",,\n";

  md +=
      "Model of the full chapter V tuning (3 primitives x CMA and MC x 10 restarts x 2000 "
      "evaluations x 6 scenarios) from the figures above:\n\n"
      "| layout | cores | time [h] | efficiency | rank 0 busy |\n|---|---|---|---|---|\n";
  std::vector<util::PlotSeries> series;
  for (Layout layout : {Layout::OneAfterAnother, Layout::RestartsAtOnce, Layout::SideBySide,
                        Layout::SideBySideRestartsAtOnce})
    for (bool capping : {true, false}) {
      util::PlotSeries line;
      for (std::size_t cores = 16; cores <= 1024; cores *= 2) {
        const ModelRow r = model(m, cores, capping, layout);
        line.name = r.layout;
        line.x.push_back(static_cast<double>(cores));
        line.y.push_back(r.efficiency);
        md += "| " + r.layout + " | " + std::to_string(cores) + " | " + fmt("%.2f", r.hours) +
              " | " + fmt("%.0f%%", 100.0 * r.efficiency) + " | " +
              fmt("%.1f%%", 100.0 * r.rank0_load) + " |\n";
        csv += "model," + r.layout + "," + std::to_string(cores) + "," + fmt("%.6g", r.hours) +
               "," + fmt("%.6g", r.efficiency) + "," + fmt("%.6g", r.rank0_load) + "\n";
      }
      series.push_back(line);
    }
  util::PlotOptions po;
  po.title = "chapter V tuning on a cluster (model): parallel efficiency";
  po.x_label = "cores";
  po.y_label = "efficiency";
  po.log_x = true;
  std::printf("%s", md.c_str());
  return bench::writeResults("mpi_scaling", o.out,
                             {{"mpi_scaling.md", md},
                              {"mpi_scaling.csv", csv},
                              {"mpi_scaling.svg", util::renderLinePlot(series, po)}})
             ? 0
             : 1;
}
