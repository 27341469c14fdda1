// limits: how long the readers take, and how much memory, on inputs far beyond the shipped ones:
// a PPDDL problem of about --ground-actions reachable ground actions (read, converted into NID
// rules, grounded by the planning task), a rules file of --rules rules, and an experience file
// of --transitions transitions. The inputs are generated into a temporary folder (not kept);
// each stage runs in a child process of its own, so that its peak resident memory is its own.
//   build/bench/limits [--ground-actions N] [--rules N] [--transitions N]
// Prints one line per stage: its wall-clock seconds, the peak resident memory, what it made.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "bench_options.h"
#include "nidplan/planning/task.h"
#include "nidplan/relational/io/experience_file.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"

namespace {

using namespace nidplan;

// A road map of n places, every place joined to every other: n (n - 1) reachable moves.
std::string roadMap(std::size_t n) {
  std::string domain =
      "(define (domain roads) (:requirements :typing :probabilistic-effects)\n"
      " (:types place) (:predicates (at ?p - place) (road ?a ?b - place))\n"
      " (:action move :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))\n"
      "  :effect (probabilistic 0.9 (and (not (at ?a)) (at ?b)))))\n";
  std::string problem = "(define (problem map) (:domain roads) (:objects";
  for (std::size_t i = 0; i < n; ++i)
    problem += " p" + std::to_string(i);
  problem += " - place)\n (:init (at p0)";
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b)
        problem += " (road p" + std::to_string(a) + " p" + std::to_string(b) + ")";
  problem += ")\n (:goal (at p" + std::to_string(n - 1) + ")))\n";
  return domain + problem;
}

const char* kSymbols =
    "move 2 action binary\nwait 1 action binary\non 2 primitive binary\n"
    "clear 1 primitive binary\nblock 1 primitive binary\n";

// `count` rules: one per action argument pattern, each with a context and two outcomes.
std::string manyRules(std::size_t count) {
  std::string rules =
      "ACTION:\n  default()\nCONTEXT:\n  --\nOUTCOMES:\n  1 <no-change>\n  0 <noise>\n";
  for (std::size_t k = 1; k < count; ++k) {
    // the contexts differ by how many clear() literals they hold: each rule its own
    rules += "\nACTION:\n  move(X Y)\nCONTEXT:\n  on(X Z) block(X) block(Y)";
    for (std::size_t c = 0; c < k % 8; ++c)
      rules += " clear(X)";
    rules += " -on(Y X)\nOUTCOMES:\n  0.7 on(X Y) -on(X Z)\n  0.3 <noise>\n";
  }
  return rules;
}

// `count` transitions over four blocks: each a state, an action and the state after it.
std::string manyTransitions(std::size_t count) {
  std::string text = "[a b c d]\n";
  const char* names[] = {"a", "b", "c", "d"};
  for (std::size_t k = 0; k < count; ++k) {
    const std::string x = names[k % 4], y = names[(k + 1) % 4], z = names[(k + 2) % 4];
    text += "# step " + std::to_string(k) + "\n";
    text += "on(" + x + " " + z + ") block(a) block(b) block(c) block(d) clear(" + x + ")\n";
    text += "move(" + x + " " + y + ")\n";
    text += "on(" + x + " " + y + ") block(a) block(b) block(c) block(d) clear(" + x + ")\n";
  }
  return text;
}

struct Stage {
  const char* name;
  std::function<std::string()> run;  // what it made, one line
};

// Runs `stage` in a child process: its seconds, its peak resident memory, its line.
void measure(const Stage& stage) {
  int fds[2];
  if (::pipe(fds) != 0)
    return;
  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string line;
    try {
      line = stage.run();
    } catch (const std::exception& e) {
      line = std::string("refused: ") + e.what();
    }
    const ssize_t written = ::write(fds[1], line.data(), line.size());
    ::_exit(written < 0 ? 1 : 0);
  }
  ::close(fds[1]);
  std::string line;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    line.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("%-22s %9.2f s %9.1f MiB   %s\n", stage.name, seconds, usage.ru_maxrss / 1024.0,
              line.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"limits: the readers' time and peak memory on very large inputs"};
  std::size_t ground_actions = 100000, rules = 10000, transitions = 1000000;
  app.add_option("--ground-actions", ground_actions,
                 "reachable ground actions of the PPDDL problem")
      ->check(CLI::PositiveNumber);
  app.add_option("--rules", rules, "rules in the rules file")->check(CLI::PositiveNumber);
  app.add_option("--transitions", transitions, "transitions in the experience file")
      ->check(CLI::PositiveNumber);
  if (const auto code = bench::parseOptions(app, argc, argv))
    return *code;

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nidplan-limits-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::size_t places =
      static_cast<std::size_t>(std::ceil((1.0 + std::sqrt(1.0 + 4.0 * ground_actions)) / 2.0));
  const std::string ppddl = (dir / "roads.pddl").string(),
                    rules_file = (dir / "rules.dat").string(),
                    experience = (dir / "experience.dat").string();
  util::writeFileAtomically(ppddl, roadMap(places));
  util::writeFileAtomically(rules_file, manyRules(rules));
  util::writeFileAtomically(experience, manyTransitions(transitions));
  std::printf("inputs: %s (%zu places), %s, %s\n", ppddl.c_str(), places, rules_file.c_str(),
              experience.c_str());
  std::printf("%-22s %11s %13s   %s\n", "stage", "wall-clock", "peak memory", "made");

  const Stage stages[] = {
      {"ppddl read",
       [&] {
         const auto [d, p] = relational::io::ppddl::readPpddl(ppddl, "");
         return std::to_string(p.objects.size()) + " objects, " + std::to_string(p.init.size()) +
                " initial facts";
       }},
      {"ppddl read+convert",
       [&] {
         const auto [d, p] = relational::io::ppddl::readPpddl(ppddl, "");
         const auto c = relational::io::convertToNid(d, p);
         return std::to_string(c.ground_actions) + " ground actions, " +
                std::to_string(c.domain.rules.rules.size()) + " rules";
       }},
      {"ppddl +ground (task)",
       [&] {
         const auto [d, p] = relational::io::ppddl::readPpddl(ppddl, "");
         const auto c = relational::io::convertToNid(d, p);
         const planning::PlanningTask task(c.domain);
         return std::to_string(task.actions().size()) + " actions in the planning task";
       }},
      {"rules read",
       [&] {
         const auto symbols = relational::io::readSymbols(kSymbols, "symbols.dat");
         relational::ObjectTable objects;
         const auto r =
             relational::io::readRules(util::readFile(rules_file), rules_file, symbols, objects);
         return std::to_string(r.rules.size()) + " rules";
       }},
      {"experience read",
       [&] {
         const auto symbols = relational::io::readSymbols(kSymbols, "symbols.dat");
         relational::ObjectTable objects;
         const auto e = relational::io::readExperiences(util::readFile(experience), experience,
                                                        symbols, objects);
         return std::to_string(e.size()) + " transitions";
       }},
  };
  for (const Stage& s : stages)
    measure(s);
  std::filesystem::remove_all(dir);
  return 0;
}
