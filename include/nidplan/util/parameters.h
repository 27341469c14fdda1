#pragma once
// Declared parameters (after OMPL's ParamSet and declareParam): each setting is declared once,
// with its meaning, its range and whether it is whole, real or a switch, and bound to the
// variable it sets, so that the command line (--set, --aico, --ompl), a tuner and the listing
// of `nidplan planners` all read the same declaration.
//
// A set holds no values of its own: its getters and setters reach the bound variables, which
// must outlive it (bind a set to an object that is not copied away, or make it when needed, as
// the options structs' parameters() do).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::util {

enum class ParameterKind { Real, Integer, Bool };
/// "real", "integer", "bool".
const char* toString(ParameterKind kind);

struct Parameter {
  std::string name;
  std::string doc;    // one line: what it sets
  std::string owner;  // whose it is, for messages: "AICO", "uct", "primitive grasp"
  ParameterKind kind = ParameterKind::Real;
  double min = 0.0, max = 0.0;  // a bool's are 0 and 1
  std::function<double()> get;
  std::function<void(double)> set;  // empty for a read-only view
  SourceLocation where;             // where a file declares it, for errors; empty if none

  double value() const { return get(); }
  bool readOnly() const { return !set; }
  /// Whether `v` is in the range, and whole for an integer, 0 or 1 for a bool.
  bool admits(double v) const;
};

class ParameterSet {
 public:
  /// `owner` names the set in messages ("AICO"); `where` is the file for an unknown name.
  explicit ParameterSet(std::string owner = "", SourceLocation where = {});

  /// Binds a parameter to `target`: a double is real, an int an integer, a bool a switch
  /// (0 or 1). Through a pointer to const the parameter can be read but not set.
  Parameter& declare(const std::string& name, const std::string& doc, double* target, double min,
                     double max);
  Parameter& declare(const std::string& name, const std::string& doc, const double* target,
                     double min, double max);
  Parameter& declare(const std::string& name, const std::string& doc, int* target, double min,
                     double max);
  Parameter& declare(const std::string& name, const std::string& doc, const int* target, double min,
                     double max);
  Parameter& declare(const std::string& name, const std::string& doc, bool* target);
  Parameter& declare(const std::string& name, const std::string& doc, const bool* target);
  /// Binds a parameter to a getter and a setter (none: read-only). The setter is only given
  /// values the declaration admits. std::logic_error if the name is declared already.
  Parameter& declare(const std::string& name, const std::string& doc, ParameterKind kind,
                     double min, double max, std::function<double()> get,
                     std::function<void(double)> set = {});
  /// Declares all of `other`'s parameters here too (bound to the same variables).
  void add(const ParameterSet& other);

  bool has(const std::string& name) const;
  /// InputError if there is none of that name: the message lists the names and, for a likely
  /// typo, the one meant.
  const Parameter& at(const std::string& name) const;
  double get(const std::string& name) const { return at(name).value(); }
  /// Sets a value; InputError if the name is unknown or the value outside the range, not whole
  /// for an integer or not 0 or 1 for a bool (nothing is changed then); std::logic_error for a
  /// read-only view.
  void set(const std::string& name, double value);
  /// Sets from "NAME=VALUE"; a bool also takes true or false. InputError for a malformed
  /// assignment, then as set().
  void setFromString(const std::string& assignment);

  const std::vector<Parameter>& all() const { return params_; }
  const Parameter& operator[](std::size_t i) const { return params_[i]; }
  std::vector<Parameter>::const_iterator begin() const { return params_.begin(); }
  std::vector<Parameter>::const_iterator end() const { return params_.end(); }
  std::vector<std::string> names() const;
  std::size_t size() const { return params_.size(); }
  bool empty() const { return params_.empty(); }
  const std::string& owner() const { return owner_; }

 private:
  std::string owner_;
  SourceLocation where_;
  std::vector<Parameter> params_;
};

/// "[1, 1000]", the range as messages and listings print it (%g).
std::string rangeText(const Parameter& p);

}  // namespace nidplan::util
