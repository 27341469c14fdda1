#include "help_markdown.h"

#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "exit_codes.h"

namespace nidplan::cli {

namespace {

// A table cell: one line, and a `|` that would end the cell escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string code(const std::string& text) {
  return text.empty() ? "" : "`" + text + "`";
}

bool isHelpFlag(const CLI::App& sub, const CLI::Option* opt) {
  return opt == sub.get_help_ptr() || opt == sub.get_help_all_ptr() || opt == sub.get_version_ptr();
}

// "TEXT", "INT ...", or "flag": what the option takes (CLI11's type name with its checks)
std::string valueOf(const CLI::Option* opt) {
  if (opt->get_type_size() == 0 || opt->get_type_name().empty())  // CLI11 types no flag
    return "flag";
  std::string v = opt->get_type_name();
  if (opt->get_expected_max() >= CLI::detail::expected_max_vector_size)
    v += " ...";
  else if (opt->get_expected_max() > 1)
    v += " (" + std::to_string(opt->get_expected_min()) + " to " +
         std::to_string(opt->get_expected_max()) + ")";
  return v;
}

std::string names(const CLI::Option* opt) {
  std::string s;
  for (const std::string& n : opt->get_snames())
    s += (s.empty() ? "" : ", ") + code("-" + n);
  for (const std::string& n : opt->get_lnames())
    s += (s.empty() ? "" : ", ") + code("--" + n);
  return s;
}

std::string usage(const CLI::App& sub) {
  std::string u = "nidplan " + sub.get_name() + " [OPTIONS]";
  for (const CLI::Option* p :
       sub.get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    std::string n = p->get_name(true, false);
    if (p->get_expected_max() > 1)
      n += "...";
    u += " " + (p->get_required() ? n : "[" + n + "]");
  }
  for (const CLI::Option* o :
       sub.get_options([](const CLI::Option* x) { return x->nonpositional(); }))
    if (o->get_required())
      u += " " + o->get_name(false, false) + " " +
           o->get_type_name().substr(0, o->get_type_name().find(':')) +  // without its checks
           (o->get_expected_max() >= CLI::detail::expected_max_vector_size ? "..." : "");
  return u;
}

void subcommandSection(std::ostream& out, const CLI::App& sub) {
  out << "## " << sub.get_name() << "\n\n" << sub.get_description() << ".\n\n";
  out << "```\n" << usage(sub) << "\n```\n\n";
  const auto positionals =
      sub.get_options([](const CLI::Option* o) { return o->get_positional(); });
  if (!positionals.empty()) {
    out << "| argument | value | required | meaning |\n|---|---|---|---|\n";
    for (const CLI::Option* p : positionals)
      out << "| " << code(p->get_name(true, false)) << " | " << cell(valueOf(p)) << " | "
          << (p->get_required() ? "yes" : "no") << " | " << cell(p->get_description()) << " |\n";
    out << "\n";
  }
  const auto options = sub.get_options(
      [&sub](const CLI::Option* o) { return o->nonpositional() && !isHelpFlag(sub, o); });
  if (!options.empty()) {
    out << "| option | value | default | meaning |\n|---|---|---|---|\n";
    for (const CLI::Option* o : options) {
      std::string meaning = o->get_description();
      if (o->get_required())
        meaning = "required; " + meaning;
      out << "| " << names(o) << " | " << cell(valueOf(o)) << " | "
          << cell(code(o->get_default_str())) << " | " << cell(meaning) << " |\n";
    }
    out << "\n";
  }
}

}  // namespace

std::string cliMarkdown(const CLI::App& app) {
  std::ostringstream out;
  out << "# nidplan command line\n\n"
      << "<!-- Generated from the program's option declarations; do not edit. Regenerate with\n"
      << "     build/tools/nidplan/nidplan help --markdown > docs/cli.md -->\n\n"
      << app.get_description() << ". Every subcommand, positional argument and option, as the "
      << "program declares them (`nidplan SUBCOMMAND --help` prints the same as text); "
      << "`nidplan --version` names the program's and the physics' version. Value types are "
      << "CLI11's (`TEXT`, `INT`, `UINT`, `FLOAT`), with the checks the program applies; "
      << "`...` marks an option that takes several values or may be repeated.\n\n";
  const auto subs = app.get_subcommands([](const CLI::App*) { return true; });
  out << "| subcommand | what it does |\n|---|---|\n";
  for (const CLI::App* s : subs)
    out << "| [`" << s->get_name() << "`](#" << s->get_name() << ") | "
        << cell(s->get_description()) << " |\n";
  out << "\n";
  for (const CLI::App* s : subs)
    subcommandSection(out, *s);
  out << "## Exit codes\n\n"
      << "The same for every subcommand (`tools/nidplan/exit_codes.h`).\n\n"
      << "| code | meaning |\n|---|---|\n";
  for (const ExitCodeDoc& e : kExitCodeDocs)
    out << "| " << static_cast<int>(e.code) << " | " << cell(e.meaning) << " |\n";
  return out.str();
}

Subcommand addHelpCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "help", "Print the command-line reference: every subcommand and option, and the exit codes");
  auto markdown = std::make_shared<bool>(false);
  sub->add_flag("--markdown", *markdown, "as Markdown (docs/cli.md is this output)");
  CLI::App* root = &app;
  return {sub, [root, markdown]() {
            if (*markdown)
              std::cout << cliMarkdown(*root);
            else
              // the formatter, not root->help(), which would describe `help` itself once parsed
              std::cout << root->get_formatter()->make_help(root, "nidplan",
                                                            CLI::AppFormatMode::All);
            return kSolved;
          }};
}

}  // namespace nidplan::cli
