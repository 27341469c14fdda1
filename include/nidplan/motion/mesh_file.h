#pragma once
// Reading a mesh file (STL, COLLADA and the other formats assimp knows) into one triangle
// mesh, and finding the file a URDF's mesh names: `package://NAME/PATH` through the package
// search path, `file://PATH`, or a path relative to the robot file's folder.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/motion/triangle_mesh.h"

namespace nidplan::motion {

/// All triangles of the file's meshes, placed by the file's node transforms (COLLADA's
/// <unit> included; its up axis is not applied: robot meshes are drawn in the link's frame)
/// and scaled by `scale` per axis. util::InputError (no place) if the file cannot be read or
/// holds no triangle.
TriangleMesh readMeshFile(const std::string& path, const Eigen::Vector3d& scale);

/// The folders `package://` URIs are looked up in: those set here first, in order, then those
/// of the ROS_PACKAGE_PATH environment variable (separated by ':'). Process-wide: the program
/// sets it once from `--package-path` before it reads a robot.
void setPackagePath(std::vector<std::string> folders);
/// The folders in the order they are searched (without ROS_PACKAGE_PATH's: those set only).
std::vector<std::string> packagePath(bool with_environment = true);

/// The file `uri` names, for a robot file in folder `robot_folder`. util::InputError (no place)
/// if a package is not found or the URI's scheme is not file:// or package://.
std::string resolveMeshUri(const std::string& uri, const std::string& robot_folder);

}  // namespace nidplan::motion
