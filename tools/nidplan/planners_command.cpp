// nidplan planners: every registered planner, relational and motion, with its parameters,
// defaults and ranges, read from their declarations; as text, or with --markdown as a
// reference page.

#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "nidplan/motion/motion_planner.h"
#include "nidplan/planning/registry.h"

namespace nidplan::cli {

namespace {

// One listing of the planners, as text or as Markdown.
class Listing {
 public:
  explicit Listing(bool markdown) : markdown_(markdown) {}

  void section(const std::string& text_heading, const std::string& markdown_heading) {
    if (markdown_)
      std::cout << "## " << markdown_heading << "\n\n";
    else if (!text_heading.empty())
      std::cout << "\n" << text_heading << "\n";
  }

  void planner(const std::string& name, const std::string& summary,
               const std::vector<const util::Parameter*>& parameters, const std::string& note) {
    if (!markdown_) {
      std::cout << name << ": " << summary << "\n";
      for (const util::Parameter* p : parameters)
        textLine(*p);
      return;
    }
    std::cout << "### " << name << "\n\n" << escaped(summary) << "\n\n";
    if (!note.empty())
      std::cout << note << "\n\n";
    if (parameters.empty()) {
      if (note.empty())
        std::cout << "No parameters.\n\n";
      return;
    }
    std::cout << "| parameter | default | range | kind | meaning |\n|---|---|---|---|---|\n";
    for (const util::Parameter* p : parameters) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", p->value());
      std::cout << "| `" << p->name << "` | " << value << " | " << util::rangeText(*p) << " | "
                << util::toString(p->kind) << " | " << escaped(p->doc) << " |\n";
    }
    std::cout << "\n";
  }

 private:
  static void textLine(const util::Parameter& p) {
    const char* kind = p.kind == util::ParameterKind::Integer ? " integer"
                       : p.kind == util::ParameterKind::Bool  ? " bool"
                                                              : "";
    char line[256];
    std::snprintf(line, sizeof line, "    %-21s default %-7g range %s%s  ", p.name.c_str(),
                  p.value(), util::rangeText(p).c_str(), kind);
    std::cout << line << p.doc << "\n";
  }

  // a table cell: '|' would end it
  static std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text)
      out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  }

  bool markdown_;
};

std::vector<const util::Parameter*> allOf(const util::ParameterSet& set) {
  std::vector<const util::Parameter*> out;
  for (const util::Parameter& p : set)
    out.push_back(&p);
  return out;
}

int list(bool markdown) {
  Listing out(markdown);
  out.section("",
              "Relational planners (`nidplan plan`, `run`, `ippc-client`: `--planner NAME`, "
              "`--set NAME=VALUE`)");
  relational::Domain empty;
  empty.rules.ensureDefaultRule();
  const planning::PlanningTask task(empty);
  for (const planning::PlannerEntry& e : planning::plannerRegistry()) {
    const auto planner = e.make(task);
    out.planner(e.name, e.summary, allOf(planner->parameters()), "");
  }
  out.section("motion planners (nidplan motion, tune, evaluate, export-rules):",
              "Motion planners (`nidplan motion`, `tune`, `evaluate`, `export-rules`, `run`: "
              "`--planner NAME`, `--aico NAME=VALUE`, `--ompl NAME=VALUE`)");
  // a planner made of others lists only the settings they have not listed
  std::set<std::string> listed;
  for (const motion::MotionPlannerEntry& e : motion::motionPlannerRegistry()) {
    const auto planner = motion::makeMotionPlanner(e.name);
    std::vector<const util::Parameter*> own;
    std::string shared;
    for (const util::Parameter& p : planner->parameters()) {
      if (listed.insert(p.owner + " " + p.name).second)
        own.push_back(&p);
      else if (shared.find(p.owner) == std::string::npos)
        shared += (shared.empty() ? "" : " and ") + p.owner;
    }
    out.planner(e.name, e.summary, own,
                shared.empty() ? "" : "Its parameters are those of " + shared + " above.");
  }
  return kSolved;
}

}  // namespace

Subcommand addPlannersCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("planners", "List the planners and their parameters");
  auto markdown = std::make_shared<bool>(false);
  sub->add_flag("--markdown", *markdown,
                "write the list as a Markdown reference (a section per planner, a table of its "
                "parameters)");
  return {sub, [markdown]() { return list(*markdown); }};
}

}  // namespace nidplan::cli
