#pragma once
// A robot as a kinematic tree, read from a URDF file with urdfdom. Links are stored parents
// first, so forward kinematics is one pass over them.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/triangle_mesh.h"

namespace nidplan::motion {

enum class JointType { Revolute, Continuous, Prismatic, Fixed };

/// A collision shape in its link's frame. URDF cylinders have their axis along z. A mesh (robot
/// links only) keeps its triangles and their convex hull in the shape's frame.
struct CollisionShape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length; sphere:
                                                   // r; mesh: its bounding box's extents
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  std::shared_ptr<const MeshShape> mesh;                     // a mesh's, shared by copies

  /// The sizes the readers accept (m). The collision checks between trajectory steps resolve
  /// the thinnest body, so a thinner one would make them take without end.
  static constexpr double kMinSize = 1e-3;
  static constexpr double kMaxSize = 1e3;
  static bool admissibleSize(double v) { return v >= kMinSize && v <= kMaxSize; }
};

/// The radius of the smallest sphere about the shape's centre that holds it (a mesh: about its
/// frame's origin).
double boundingRadius(const CollisionShape& shape);

struct Link {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  int parent_link = -1;
  std::vector<CollisionShape> shapes;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at q = 0, in parent
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  double lower = 0.0;                                        // continuous joints: -inf / +inf
  double upper = 0.0;
  int dof_index = -1;  // index into q; -1 for fixed joints
};

class RobotModel {
 public:
  /// Reads a URDF file. util::IoError if it cannot be read; util::InputError ("FILE:LINE:
  /// message") if it is not a valid tree of supported joints (revolute, continuous,
  /// prismatic, fixed) with limits on every revolute and prismatic joint, or a mesh it names
  /// cannot be found or read (mesh_file.h: package://, file:// or beside the robot file).
  static RobotModel fromFile(const std::string& path);
  /// The same from text; `file_name` is used in error messages only.
  static RobotModel fromString(const std::string& urdf_text, const std::string& file_name);

  const std::string& name() const { return name_; }
  const std::string& fileName() const { return file_name_; }
  int dof() const { return static_cast<int>(dof_joints_.size()); }
  int linkCount() const { return static_cast<int>(links_.size()); }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Link& link(int i) const { return links_[i]; }
  const Joint& joint(int i) const { return joints_[i]; }
  /// The joint that drives coordinate i of q.
  const Joint& dofJoint(int i) const { return joints_[dof_joints_[i]]; }
  std::vector<std::string> dofNames() const;

  /// Index of a link / of a moving joint's coordinate in q; util::InputError if unknown.
  int linkIndex(const std::string& name) const;
  int dofIndex(const std::string& joint_name) const;
  bool hasLink(const std::string& name) const;

  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  /// The coordinates of the moving joints on the path from the root to `link`, root first.
  const std::vector<int>& ancestorDofs(int link) const { return ancestor_dofs_[link]; }

 private:
  std::string name_;
  std::string file_name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> dof_joints_;
  std::vector<std::vector<int>> ancestor_dofs_;
};

}  // namespace nidplan::motion
