#include "nidplan/view/trajectory_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"

namespace nidplan::view {
namespace {

// The cells of one line, each with its 1-based column.
std::vector<std::pair<std::string, int>> cells(const std::string& line) {
  std::vector<std::pair<std::string, int>> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = line.find(',', from);
    out.push_back({line.substr(from, comma == std::string::npos ? std::string::npos : comma - from),
                   static_cast<int>(from) + 1});
    if (comma == std::string::npos)
      return out;
    from = comma + 1;
  }
}

}  // namespace

Eigen::MatrixXd readTrajectoryCsv(const motion::RobotModel& robot, const std::string& path) {
  std::istringstream in(util::readFile(path));
  const std::vector<std::string> joints = robot.dofNames();
  std::string expected = "t";
  for (const std::string& j : joints)
    expected += "," + j;
  std::vector<std::vector<double>> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (number == 1) {
      if (line != expected)
        throw util::InputError({path, 1, 0}, "the header is not that of the robot " + robot.name() +
                                                 "'s " + std::to_string(joints.size()) +
                                                 " joints: expected '" + expected + "'");
      continue;
    }
    if (line.empty())
      continue;
    const auto c = cells(line);
    if (c.size() != joints.size() + 1)
      throw util::InputError({path, number, 0}, std::to_string(c.size()) +
                                                    " values, and a row has t and one value "
                                                    "for each of the robot " +
                                                    robot.name() + "'s " +
                                                    std::to_string(joints.size()) + " joints");
    std::vector<double> row;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const std::string& text = c[k].first;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
        throw util::InputError({path, number, c[k].second},
                               "'" + text + "' is not a finite number" +
                                   (k == 0 ? std::string(" (t)") : " (" + joints[k - 1] + ")"));
      if (k == 0) {
        if (v != static_cast<double>(rows.size()))
          throw util::InputError({path, number, 1}, "t is " + text + ", expected " +
                                                        std::to_string(rows.size()) +
                                                        ": the rows are the time steps in order");
        continue;
      }
      row.push_back(v);
    }
    rows.push_back(row);
  }
  if (rows.empty())
    throw util::InputError({path, std::max(number, 1), 0},
                           "no time step: a trajectory needs a row");
  Eigen::MatrixXd q(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(joints.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t j = 0; j < joints.size(); ++j)
      q(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = rows[r][j];
  return q;
}

}  // namespace nidplan::view
