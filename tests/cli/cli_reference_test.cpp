// docs/cli.md is `nidplan help --markdown`, and that output documents every option the
// program's own --help lists, with the exit codes of exit_codes.h.

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "../tools/nidplan/exit_codes.h"
#include "support/run_nidplan.h"

namespace {

using nidplan::testing::CommandResult;
using nidplan::testing::readText;
using nidplan::testing::runNidplan;

const std::string kSubcommands[] = {"plan",   "convert", "planners",     "ippc-client",
                                    "motion", "tune",    "export-rules", "evaluate",
                                    "run",    "learn",   "view",         "help"};

// The part of the Markdown from "## NAME" to the next "## ".
std::string section(const std::string& md, const std::string& name) {
  const std::size_t at = md.find("\n## " + name + "\n");
  if (at == std::string::npos)
    return "";
  const std::size_t end = md.find("\n## ", at + 1);
  return md.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(CliReference, DocsCliMdIsTheProgramsOutput) {
  const CommandResult r = runNidplan("help --markdown");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string doc = readText(std::string(NIDPLAN_SOURCE_DIR) + "/docs/cli.md");
  EXPECT_TRUE(r.out == doc)
      << "docs/cli.md differs from `nidplan help --markdown`: the options changed, or the file "
         "was edited by hand. Regenerate it:\n  build/tools/nidplan/nidplan help --markdown > "
         "docs/cli.md";
}

TEST(CliReference, EveryOptionOfEverySubcommandsHelpIsDocumentedInItsSection) {
  const std::string md = runNidplan("help --markdown").out;
  // an option line of CLI11's help: "  -q,--quiet  ..." or "  --trials UINT:POSITIVE=10 ..."
  const std::regex long_option("\\n +(?:-[a-zA-Z],)?(--[a-z][a-z0-9-]*)");
  for (const std::string& sub : kSubcommands) {
    SCOPED_TRACE(sub);
    const std::string text = section(md, sub);
    ASSERT_NE(text, "") << "no section ## " << sub;
    const CommandResult help = runNidplan(sub + " --help");
    ASSERT_EQ(help.code, 0) << help.err;
    std::set<std::string> options;
    for (auto it = std::sregex_iterator(help.out.begin(), help.out.end(), long_option);
         it != std::sregex_iterator(); ++it)
      options.insert((*it)[1].str());
    options.erase("--help");
    EXPECT_FALSE(options.empty() && sub != "planners") << help.out;
    for (const std::string& o : options)
      EXPECT_NE(text.find("`" + o + "`"), std::string::npos) << o << " is not in ## " << sub;
  }
}

TEST(CliReference, DefaultsTypesAndRequiredOptionsAreThoseTheProgramDeclares) {
  const std::string md = runNidplan("help --markdown").out;
  // plan --trials is a positive count with default 10; convert's -o is required
  EXPECT_NE(section(md, "plan").find("| `--trials` | UINT:POSITIVE | `10` | number of trials |"),
            std::string::npos)
      << section(md, "plan");
  EXPECT_NE(section(md, "convert").find("| `-o`, `--out` | TEXT |  | required; "),
            std::string::npos)
      << section(md, "convert");
  EXPECT_NE(section(md, "plan").find("| `--json` | flag |"), std::string::npos);
  // a planner list holds '|', which must not end the table cell
  EXPECT_NE(section(md, "plan").find("prada\\|aprada"), std::string::npos);
}

TEST(CliReference, TheExitCodesAreThoseOfExitCodesH) {
  const std::string codes = section(runNidplan("help --markdown").out, "Exit codes");
  ASSERT_NE(codes, "");
  for (const auto& e : nidplan::cli::kExitCodeDocs)
    EXPECT_NE(codes.find("| " + std::to_string(static_cast<int>(e.code)) + " | " +
                         std::string(e.meaning).substr(0, 20)),
              std::string::npos)
        << e.code;
  EXPECT_EQ(codes.find("| 5 |"), std::string::npos);  // 4, interrupted, is the last
}

TEST(CliReference, PlainHelpListsEverySubcommand) {
  const CommandResult r = runNidplan("help");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string& sub : kSubcommands)
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

}  // namespace
