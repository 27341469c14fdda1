#pragma once
// Reading back a trajectory as `nidplan motion -o` writes it (motion::trajectoryCsv), for
// `nidplan view`.

#include <Eigen/Core>
#include <string>

#include "nidplan/motion/robot_model.h"

namespace nidplan::view {

/// The (T + 1) x n trajectory of a CSV file: the header "t,JOINT,..." names the robot's joints
/// in its order, then a row per time step, its index t (0, 1, ...) and a finite value per
/// joint. util::IoError if the file cannot be read; util::InputError at FILE:LINE (and column)
/// for a header that names other joints, a row of another length, a value that is not a finite
/// number, a t out of order, or no row at all.
Eigen::MatrixXd readTrajectoryCsv(const motion::RobotModel& robot, const std::string& path);

}  // namespace nidplan::view
