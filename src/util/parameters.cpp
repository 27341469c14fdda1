#include "nidplan/util/parameters.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "nidplan/util/nearest_name.h"

namespace nidplan::util {

namespace {

std::string number(double v) {
  char text[64];  // %g: 1e+08, not 100000000.000000
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The error at the file that declares the parameter, when a file does.
InputError errorAt(const SourceLocation& where, const std::string& message) {
  return where.file.empty() ? InputError(message) : InputError(where, message);
}

std::string whose(const std::string& name, const std::string& owner) {
  return "parameter '" + name + "'" + (owner.empty() ? "" : " of " + owner);
}

// Binds to a variable of type T, read-only through a pointer to const.
template <typename T>
Parameter& bindTo(ParameterSet& set, const std::string& name, const std::string& doc,
                  ParameterKind kind, double min, double max, T* target) {
  std::function<void(double)> setter;
  if constexpr (!std::is_const_v<T>) {
    setter = [target](double v) {
      if constexpr (std::is_same_v<T, bool>)
        *target = v != 0.0;
      else
        *target = static_cast<T>(v);
    };
  }
  return set.declare(
      name, doc, kind, min, max, [target] { return static_cast<double>(*target); },
      std::move(setter));
}

}  // namespace

const char* toString(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::Real:
      return "real";
    case ParameterKind::Integer:
      return "integer";
    case ParameterKind::Bool:
      return "bool";
  }
  return "?";
}

bool Parameter::admits(double v) const {
  if (!(v >= min && v <= max))
    return false;
  if (kind == ParameterKind::Integer)
    return v == std::floor(v);
  if (kind == ParameterKind::Bool)
    return v == 0.0 || v == 1.0;
  return true;
}

std::string rangeText(const Parameter& p) {
  return "[" + number(p.min) + ", " + number(p.max) + "]";
}

ParameterSet::ParameterSet(std::string owner, SourceLocation where)
    : owner_(std::move(owner)), where_(std::move(where)) {}

Parameter& ParameterSet::declare(const std::string& name, const std::string& doc, double* target,
                                 double min, double max) {
  return bindTo(*this, name, doc, ParameterKind::Real, min, max, target);
}
Parameter& ParameterSet::declare(const std::string& name, const std::string& doc,
                                 const double* target, double min, double max) {
  return bindTo(*this, name, doc, ParameterKind::Real, min, max, target);
}
Parameter& ParameterSet::declare(const std::string& name, const std::string& doc, int* target,
                                 double min, double max) {
  return bindTo(*this, name, doc, ParameterKind::Integer, min, max, target);
}
Parameter& ParameterSet::declare(const std::string& name, const std::string& doc, const int* target,
                                 double min, double max) {
  return bindTo(*this, name, doc, ParameterKind::Integer, min, max, target);
}
Parameter& ParameterSet::declare(const std::string& name, const std::string& doc, bool* target) {
  return bindTo(*this, name, doc, ParameterKind::Bool, 0.0, 1.0, target);
}
Parameter& ParameterSet::declare(const std::string& name, const std::string& doc,
                                 const bool* target) {
  return bindTo(*this, name, doc, ParameterKind::Bool, 0.0, 1.0, target);
}

Parameter& ParameterSet::declare(const std::string& name, const std::string& doc,
                                 ParameterKind kind, double min, double max,
                                 std::function<double()> get, std::function<void(double)> set) {
  if (has(name))
    throw std::logic_error("parameter '" + name + "' declared twice in " + owner_);
  // an int bound to a range it cannot hold would wrap where the check let a value through
  if (kind == ParameterKind::Integer && !(min >= -2147483648.0 && max <= 2147483647.0))
    throw std::logic_error("integer parameter '" + name + "' declared beyond an int's range");
  Parameter p;
  p.name = name;
  p.doc = doc;
  p.owner = owner_;
  p.kind = kind;
  p.min = min;
  p.max = max;
  p.get = std::move(get);
  p.set = std::move(set);
  p.where = where_;
  params_.push_back(std::move(p));
  return params_.back();
}

void ParameterSet::add(const ParameterSet& other) {
  for (const Parameter& p : other.params_) {
    if (has(p.name))
      throw std::logic_error("parameter '" + p.name + "' of " + p.owner + " declared twice in " +
                             owner_);
    params_.push_back(p);
  }
}

bool ParameterSet::has(const std::string& name) const {
  for (const Parameter& p : params_)
    if (p.name == name)
      return true;
  return false;
}

std::vector<std::string> ParameterSet::names() const {
  std::vector<std::string> out;
  for (const Parameter& p : params_)
    out.push_back(p.name);
  return out;
}

const Parameter& ParameterSet::at(const std::string& name) const {
  for (const Parameter& p : params_)
    if (p.name == name)
      return p;
  std::string known;
  for (const Parameter& q : params_)
    known += (known.empty() ? "" : ", ") + q.name;
  std::string message = "unknown parameter '" + name + "' (" +
                        (owner_.empty() ? std::string("known") : owner_ + " has") + ": " +
                        (known.empty() ? "none" : known) + ")";
  if (const auto meant = nearestName(name, names()))
    message += "; did you mean '" + *meant + "'?";
  throw errorAt(where_, message);
}

void ParameterSet::set(const std::string& name, double value) {
  const Parameter& p = at(name);
  if (!p.admits(value)) {
    const std::string what = p.kind == ParameterKind::Bool ? "must be 0 or 1 (false or true)"
                             : p.kind == ParameterKind::Integer
                                 ? "must be a whole number in " + rangeText(p)
                                 : "must lie in " + rangeText(p);
    throw errorAt(p.where, whose(p.name, p.owner) + " " + what + ", got " + number(value));
  }
  if (p.readOnly())
    throw std::logic_error(whose(p.name, p.owner) + " is read-only here");
  p.set(value);
}

void ParameterSet::setFromString(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw errorAt(where_, "expected NAME=VALUE, got '" + assignment + "'");
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const Parameter& p = at(name);
  if (p.kind == ParameterKind::Bool && (text == "true" || text == "false")) {
    set(name, text == "true" ? 1.0 : 0.0);
    return;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0')
    throw errorAt(p.where, whose(name, p.owner) + ": '" + text + "' is not a number");
  set(name, v);
}

}  // namespace nidplan::util
