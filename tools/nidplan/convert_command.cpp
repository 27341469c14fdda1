// nidplan convert domain.pddl [problem.pddl] -o DIR: PPDDL -> libPRADA files.

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

struct ConvertOptions {
  std::vector<std::string> files;
  std::string out;
};

int run(const ConvertOptions& o) {
  using namespace relational::io;
  const auto [d, p] = ppddl::readPpddl(o.files[0], o.files.size() > 1 ? o.files[1] : "");
  const ConvertedProblem c = convertToNid(d, p);
  const relational::Domain& dom = c.domain;
  // everything is converted and formatted before the first file is written
  const std::string symbols = "# " + d.name + " / " + p.name +
                              ", converted from PPDDL by nidplan\n" + writeSymbols(dom.symbols);
  const std::string rules = writeRules(dom.rules, dom.symbols, dom.objects);
  const std::string state = writeState(dom.state, dom.symbols, dom.objects);
  const std::string reward = writeGoal(dom.goal, dom.symbols, dom.objects);
  const std::string dir = o.out + "/";
  const std::vector<std::pair<std::string, std::string>> files = {{dir + "symbols.dat", symbols},
                                                                  {dir + "rules.dat", rules},
                                                                  {dir + "state.dat", state},
                                                                  {dir + "reward.dat", reward}};
  // all four or none: a folder in the way of one must not leave the others new
  for (const auto& f : files) {
    util::checkWritable(f.first, true);
    util::checkNotAnInput(f.first, o.files);  // a PPDDL file named rules.dat, say
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec)
    throw util::IoError("cannot create " + o.out + ": " + ec.message());
  util::writeFilesAtomically(files);
  std::printf(
      "%s: %zu objects, %zu ground actions, %zu rules (%zu static facts compiled away) -> %s\n",
      p.name.c_str(), dom.objects.size(), c.ground_actions, dom.rules.rules.size(), c.static_facts,
      o.out.c_str());
  return kSolved;
}

}  // namespace

Subcommand addConvertCommand(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* sub =
      app.add_subcommand("convert", "Convert a PPDDL problem into libPRADA files (NID rules)");
  sub->add_option("PPDDL", o->files, "domain.pddl [problem.pddl]")->required()->expected(1, 2);
  sub->add_option("-o,--out", o->out,
                  "folder to write symbols.dat, rules.dat, state.dat, reward.dat")
      ->required();
  return {sub, [o]() { return run(*o); }};
}

}  // namespace nidplan::cli
