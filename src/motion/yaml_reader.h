#pragma once
// Reading YAML values with FILE:LINE:COL errors (private to the motion module).

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::motion {

/// Reads a YAML file whose top level must be a map; `what` completes "... must be a YAML map"
/// style messages ("a primitive"). util::IoError if unreadable, util::InputError at the place
/// of a syntax error or of a key given twice in one map (yaml-cpp keeps the first silently).
YAML::Node loadYamlMap(const std::string& path, const std::string& what);
/// The same for `text`, reported as the file `path`.
YAML::Node parseYamlMap(const std::string& text, const std::string& path, const std::string& what);

/// Runs `read` (which reads `path`), turning any yaml-cpp error its checks did not foresee
/// (a conversion, a subscript of a scalar) into a util::InputError at the place yaml-cpp gives.
template <typename Read>
auto withYamlErrors(const std::string& path, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null())
      throw util::InputError(util::SourceLocation{path, 0, 0}, e.msg);
    throw util::InputError(util::SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

struct YamlReader {
  std::string file;

  util::SourceLocation at(const YAML::Node& n) const {
    if (!n.IsDefined())  // a missing key has no place in the file
      return {file, 0, 0};
    const YAML::Mark m = n.Mark();
    return {file, m.line + 1, m.column + 1};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw util::InputError(at(n), msg);
  }
  /// parent[key], which must be there: missing, it is reported at the parent's place (a
  /// missing key has none of its own).
  YAML::Node need(const YAML::Node& parent, const char* key, const std::string& what) const {
    const YAML::Node n = parent[key];
    if (!n)
      fail(parent, what + ": missing " + key + ":");
    return n;
  }
  double number(const YAML::Node& n, const std::string& what) const {
    double x = 0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected a number");
    }
    if (!std::isfinite(x))  // .nan and .inf pass every range check below
      fail(n, what + ": expected a finite number");
    return x;
  }
  bool flag(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected true or false");
    }
  }
  /// Fails at the first key of the map `n` that is not one of `known`: a misspelt key
  /// (`precsion:`) would otherwise leave its default in force without a word.
  void onlyKeys(const YAML::Node& n, std::initializer_list<const char*> known,
                const std::string& what) const {
    if (!n.IsMap())
      return;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      bool ok = false;
      for (const char* k : known)
        ok = ok || key == k;
      if (ok)
        continue;
      std::string list;
      for (const char* k : known)
        list += (list.empty() ? "" : ", ") + std::string(k);
      fail(kv.first, what + ": unknown key '" + key + "' (known: " + list + ")");
    }
  }
  /// `n` itself, which must be a map; `shape` says what it should hold.
  const YAML::Node& map(const YAML::Node& n, const std::string& what,
                        const std::string& shape) const {
    if (!n.IsMap())
      fail(n, what + ": expected a map, " + shape);
    return n;
  }
  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n || !n.IsScalar())
      fail(n, what + ": expected a string");
    return n.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence())
      fail(n, what + ": expected a list of numbers");
    std::vector<double> v;
    for (const YAML::Node& x : n)
      v.push_back(number(x, what));
    return v;
  }
  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& what) const {
    std::vector<double> v = numbers(n, what);
    if (v.size() != 3)
      fail(n, what + ": expected 3 numbers");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  // position and rpy (roll about x, pitch about y, yaw about z, as URDF) of a map.
  Eigen::Isometry3d pose(const YAML::Node& n, const std::string& what) const {
    map(n, what, "{position: [x, y, z], rpy: [r, p, y]}");
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    if (n["position"]) {
      x.translation() = vector3(n["position"], "position");
      // as sizes are: far beyond any robot's reach, a pose only makes the optimizers churn
      if (x.translation().cwiseAbs().maxCoeff() > 1000.0)
        fail(n["position"], what + " position: each coordinate from -1000 to 1000 m");
    }
    if (n["rpy"]) {
      Eigen::Vector3d r = vector3(n["rpy"], "rpy");
      x.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    }
    return x;
  }
};

}  // namespace nidplan::motion
