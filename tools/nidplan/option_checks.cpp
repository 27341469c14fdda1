#include "option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "nidplan/util/error.h"

namespace nidplan::cli {

namespace {

// The value, if the whole text is a finite number.
bool parseNumber(const std::string& text, double* x) {
  char* end = nullptr;
  *x = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(*x);
}

}  // namespace

const CLI::Validator kPositive(
    [](std::string& text) -> std::string {
      double x = 0;
      return parseNumber(text, &x) && x > 0 ? "" : "must be a positive number, got " + text;
    },
    "POSITIVE");

const CLI::Validator kNonNegative(
    [](std::string& text) -> std::string {
      double x = 0;
      return parseNumber(text, &x) && x >= 0 ? "" : "must be a number of 0 or more, got " + text;
    },
    "NONNEGATIVE");

const CLI::Validator kUnitInterval(
    [](std::string& text) -> std::string {
      double x = 0;
      return parseNumber(text, &x) && x >= 0 && x <= 1 ? ""
                                                       : "must be a number in [0, 1], got " + text;
    },
    "[0, 1]");

CLI::Option* addThreadsOption(CLI::App* sub, std::size_t* threads, const std::string& what) {
  const CLI::Validator count(
      [](std::string& text) -> std::string {
        double x = 0;
        return parseNumber(text, &x) && x >= 0 && x <= 1024 && x == std::floor(x)
                   ? ""
                   : "must be a whole number from 0 (all cores) to 1024, got " + text;
      },
      "0..1024");
  return sub->add_option("--threads", *threads, what)->check(count)->capture_default_str();
}

CLI::Option* addSeedOption(CLI::App* sub, std::uint64_t* seed, const std::string& what) {
  const CLI::Validator whole(
      [](std::string& text) -> std::string {
        // CLI11 converts with base detection: 010 would be 8, 08 an error
        const bool digits = !text.empty() &&
                            text.find_first_not_of("0123456789") == std::string::npos &&
                            (text.size() == 1 || text[0] != '0');
        errno = 0;
        if (digits)
          std::strtoull(text.c_str(), nullptr, 10);
        return digits && errno != ERANGE ? ""
                                         : "must be a whole number from 0 to 2^64 - 1 (no leading "
                                           "zeros), got " +
                                               text;
      },
      "0..2^64-1");
  return sub->add_option("--seed", *seed, what)->check(whole)->capture_default_str();
}

CLI::Option* addNoiseLevelOption(CLI::App* sub, double* noise, const std::string& what) {
  return sub->add_option("--noise", *noise, "noise level in metres: " + what)
      ->capture_default_str()
      ->check(kNonNegative);
}

CLI::Option* addNoiseRangeOption(CLI::App* sub, std::string* range) {
  return sub
      ->add_option("--noise", *range,
                   "noise levels FROM:TO:STEP in metres (uniform noise on the objects' x and y)")
      ->capture_default_str();
}

TunedOption parseTunedOption(const std::string& value) {
  const auto eq = value.find('=');
  if (eq == std::string::npos || eq == 0 || std::filesystem::is_regular_file(value))
    return {"", value};
  return {value.substr(0, eq), value.substr(eq + 1)};
}

void checkTunedAction(const TunedOption& tuned, const std::string& action,
                      const std::string& primitive_file) {
  if (!tuned.action.empty() && tuned.action != action)
    throw util::InputError("--tuned " + tuned.action + "=" + tuned.file + ": " + primitive_file +
                           " executes " + action + ", not " + tuned.action);
}

}  // namespace nidplan::cli
