#pragma once
// Reading YAML values with FILE:LINE:COL errors (private to the motion module).

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::motion {

/// Reads a YAML file whose top level must be a map; `what` completes "... must be a YAML map"
/// style messages ("a primitive"). util::IoError if unreadable, util::InputError at the place
/// of a syntax error.
YAML::Node loadYamlMap(const std::string& path, const std::string& what);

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
  double number(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected a number");
    }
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
  Eigen::Isometry3d pose(const YAML::Node& n) const {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    if (n["position"])
      x.translation() = vector3(n["position"], "position");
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
