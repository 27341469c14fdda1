#include "nidplan/motion/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <string_view>
#include <utility>

#include "nidplan/motion/mesh_file.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "unclosed_element.h"

namespace nidplan::motion {
namespace {

// urdfdom reports why a file is invalid only through console_bridge and then returns null;
// this handler keeps those messages so they can go into the InputError.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
  }
  std::vector<std::string> errors;
};

constexpr int kMaxXmlDepth = 256;

// console_bridge's handler is process-wide.
std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

int lineOfOffset(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// The line of the element named `name`, preferring a <joint>, then a <link>; 0 if not found.
int lineOfName(const std::string& text, const std::string& name) {
  if (name.empty())
    return 0;
  const std::string attr = "name=\"" + name + "\"";
  for (const char* tag : {"<joint", "<link"}) {
    std::size_t pos = 0;
    while ((pos = text.find(attr, pos)) != std::string::npos) {
      std::size_t open = text.rfind('<', pos);
      if (open != std::string::npos && text.compare(open, std::string(tag).size(), tag) == 0)
        return lineOfOffset(text, open);
      pos += attr.size();
    }
  }
  std::size_t pos = text.find(attr);
  return pos == std::string::npos ? 0 : lineOfOffset(text, pos);
}

// Names urdfdom puts in its messages, as [name] or 'name'.
std::vector<std::string> namesInMessage(const std::string& msg) {
  std::vector<std::string> names;
  for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'\'', '\''}}) {
    std::size_t pos = 0;
    while ((pos = msg.find(open, pos)) != std::string::npos) {
      std::size_t end = msg.find(close, pos + 1);
      if (end == std::string::npos)
        break;
      names.push_back(msg.substr(pos + 1, end - pos - 1));
      pos = end + 1;
    }
  }
  return names;
}

// The line of a <joint> whose type attribute urdfdom does not know, for its vague message.
int lineOfUnknownJointType(const std::string& text, std::string* joint_name) {
  static const char* known[] = {"revolute", "continuous", "prismatic",
                                "fixed",    "floating",   "planar"};
  std::size_t pos = 0;
  while ((pos = text.find("<joint", pos)) != std::string::npos) {
    std::size_t end = text.find('>', pos);
    std::string tag = text.substr(pos, end - pos);
    std::size_t t = tag.find("type=\"");
    if (t != std::string::npos) {
      std::string type = tag.substr(t + 6, tag.find('"', t + 6) - t - 6);
      if (std::find(std::begin(known), std::end(known), type) == std::end(known)) {
        std::size_t n = tag.find("name=\"");
        if (n != std::string::npos)
          *joint_name = tag.substr(n + 6, tag.find('"', n + 6) - n - 6);
        return lineOfOffset(text, pos);
      }
    }
    pos += 6;
  }
  return 0;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  x.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return x;
}

urdf::ModelInterfaceSharedPtr parseWithMessages(const std::string& text, std::string* message) {
  std::lock_guard<std::mutex> lock(parseMutex());
  CapturingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    handler.errors.push_back(e.what());
  }
  console_bridge::useOutputHandler(previous);
  std::string joined;
  for (const std::string& e : handler.errors)
    joined += (joined.empty() ? "" : "; ") + e;
  *message = joined;
  return model;
}

// The robot file's text and name, for errors at a line of it.
struct UrdfText {
  const std::string& text;
  const std::string& file;

  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw util::InputError(util::SourceLocation{file, line, 0}, msg);
  }
  int lineOf(const std::string& name) const { return lineOfName(text, name); }
};

// tinyxml 2.6 steps over a multi-byte UTF-8 sequence by its lead byte alone: one cut short at
// the end of the text takes it past the terminating zero (found by fuzz/urdf). A robot file is
// text, so bytes that are not UTF-8, and zero bytes, are refused before any XML parser sees them.
void checkUtf8Text(const UrdfText& u) {
  const std::string& t = u.text;
  auto hex = [](unsigned char c) {
    const char* digits = "0123456789ABCDEF";
    return std::string{digits[c >> 4], digits[c & 15]};
  };
  int line = 1;
  for (std::size_t i = 0; i < t.size();) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c == '\n')
      ++line;
    if (c == 0)
      u.fail(line, "not text: a zero byte");
    const std::size_t length = c < 0x80                ? 1
                               : c >= 0xC2 && c < 0xE0 ? 2
                               : c >= 0xE0 && c < 0xF0 ? 3
                               : c >= 0xF0 && c < 0xF5 ? 4
                                                       : 0;
    if (length == 0)
      u.fail(line, "not UTF-8 text: the byte 0x" + hex(c) + " cannot start a character");
    for (std::size_t k = 1; k < length; ++k)
      if (i + k >= t.size() || (static_cast<unsigned char>(t[i + k]) & 0xC0) != 0x80)
        u.fail(line, "not UTF-8 text: the character that starts with the byte 0x" + hex(c) +
                         " ends after " + std::to_string(k) + " of its " + std::to_string(length) +
                         " bytes");
    i += length;
  }
}

// tinyxml parses nested elements by recursion: a file nested some ten thousand deep
// overflows its stack. A robot nests a few levels.
void checkNestingDepth(const UrdfText& u) {
  const std::string& text = u.text;
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line;
    if (text[i] != '<' || i + 1 >= text.size())
      continue;
    // a commented-out block of links is common in robot files: its tags nest nothing
    for (const auto& [open, close] :
         {std::pair<std::string_view, std::string_view>{"<!--", "-->"}, {"<![CDATA[", "]]>"}}) {
      if (text.compare(i, open.size(), open) != 0)
        continue;
      const std::size_t end = std::min(text.find(close, i + open.size()), text.size());
      line += static_cast<int>(std::count(text.begin() + i, text.begin() + end, '\n'));
      i = end;  // an unclosed comment is tinyxml's to report
      break;
    }
    if (i >= text.size() || text[i] != '<')
      continue;
    const char next = text[i + 1];
    if (next == '/')
      --depth;
    else if (next != '!' && next != '?') {
      const std::size_t close = text.find('>', i);
      if (close == std::string::npos || text[close - 1] != '/')
        ++depth;
    }
    if (depth > kMaxXmlDepth)
      u.fail(line, "elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
  }
}

// urdfdom drops tinyxml's error position; ask tinyxml (urdfdom's own parser) for it.
void checkXml(const UrdfText& u) {
  TiXmlDocument doc;
  doc.Parse(u.text.c_str());
  const int last_line =
      std::max(1, static_cast<int>(std::count(u.text.begin(), u.text.end(), '\n')));
  if (!doc.Error()) {  // urdfdom would say "could not find the 'robot' element", nowhere
    const TiXmlElement* root = doc.RootElement();
    if (root == nullptr)
      u.fail(last_line, "the file holds no element (a URDF is one <robot> element)");
    if (std::string(root->Value()) != "robot")
      u.fail(root->Row(), "the file's element is <" + std::string(root->Value()) +
                              ">, not <robot> (a URDF is one <robot> element)");
    return;
  }
  if (doc.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY)  // tinyxml gives no place
    u.fail(last_line, "unreadable XML: the file holds no element (a URDF is one <robot> element)");
  // past the end, tinyxml counts a line that is not there
  const int row = std::clamp(doc.ErrorRow(), 1, last_line + 1);
  if (const auto open = detail::firstUnclosedElement(u.text);
      open && (doc.ErrorId() == TiXmlBase::TIXML_ERROR_READING_END_TAG ||
               (open->found.empty() ? doc.ErrorRow() > last_line : open->found_line == row))) {
    if (open->found.empty())
      u.fail(open->found_line, "unreadable XML: the file ends inside <" + open->name +
                                   ">, which opens at line " + std::to_string(open->line));
    u.fail(open->found_line, "unreadable XML: </" + open->found + "> before the end of <" +
                                 open->name + ">, which opens at line " +
                                 std::to_string(open->line));
  }
  throw util::InputError(util::SourceLocation{u.file, std::min(row, last_line), doc.ErrorCol()},
                         std::string("unreadable XML: ") + doc.ErrorDesc());
}

// urdfdom's model of the file. It leaves out an element it cannot read (a collision shape with
// a bad radius, say) and goes on; a robot without that shape would plan through obstacles, so
// any message it gave is an error, at the line of a name the message gives.
urdf::ModelInterfaceSharedPtr parseUrdf(const UrdfText& u) {
  std::string message;
  urdf::ModelInterfaceSharedPtr model = parseWithMessages(u.text, &message);
  if (!model || !message.empty()) {
    std::string joint_name;
    int line = 0;
    if (message.find("no known type") != std::string::npos ||
        message.find("unknown type") != std::string::npos)
      line = lineOfUnknownJointType(u.text, &joint_name);
    for (const std::string& n : namesInMessage(message)) {
      if (line == 0)
        line = u.lineOf(n);
    }
    u.fail(line, "invalid robot file: " +
                     (message.empty() ? std::string("urdfdom rejected it") : message));
  }
  return model;
}

// urdfdom keeps the last of two joints that share a child link: a loop it does not report.
void checkOneParentEach(const UrdfText& u, const urdf::ModelInterface& model) {
  std::map<std::string, std::vector<std::string>> parents_of;
  for (const auto& [name, joint] : model.joints_)
    parents_of[joint->child_link_name].push_back(name);
  for (const auto& [child, joints] : parents_of) {
    if (joints.size() < 2)
      continue;
    std::string later = joints[0];
    for (const std::string& j : joints)
      if (u.lineOf(j) > u.lineOf(later))
        later = j;
    std::string list;
    for (const std::string& j : joints)
      list += (list.empty() ? "'" : ", '") + j + "'";
    u.fail(u.lineOf(later), "link '" + child + "' is the child of joints " + list +
                                ": the robot is not a tree (a kinematic loop)");
  }
}

// A joint whose parent lies below its child closes a loop that hangs from no root: urdfdom
// takes the one link without a parent as the root and says nothing of the rest.
void checkAllReachable(const UrdfText& u, const urdf::ModelInterface& model) {
  std::set<std::string> reached;
  std::vector<urdf::LinkConstSharedPtr> todo{model.getRoot()};
  while (!todo.empty()) {
    const urdf::LinkConstSharedPtr l = todo.back();
    todo.pop_back();
    if (!l || !reached.insert(l->name).second)
      continue;
    for (const urdf::LinkSharedPtr& c : l->child_links)
      todo.push_back(c);
  }
  std::size_t cut_off = 0;
  std::string cut_link;  // the unreached link written first
  for (const auto& [name, link] : model.links_)
    if (!reached.count(name)) {
      ++cut_off;
      if (cut_link.empty() || u.lineOf(name) < u.lineOf(cut_link))
        cut_link = name;
    }
  if (cut_off == 0)
    return;
  // Up from it through parent joints until a link comes round again: the joint into that
  // link closes the loop (the link may hang below the loop rather than on it).
  std::set<std::string> on_path;
  urdf::LinkConstSharedPtr l = model.getLink(cut_link);
  while (l && l->parent_joint && on_path.insert(l->name).second)
    l = model.getLink(l->parent_joint->parent_link_name);
  const std::string joint = l && l->parent_joint ? l->parent_joint->name : cut_link;
  u.fail(u.lineOf(joint), std::to_string(cut_off) + " link" + (cut_off == 1 ? "" : "s") +
                              " cannot be reached from the root link '" + model.getRoot()->name +
                              "' (joint '" + joint +
                              "' closes a kinematic loop): the robot is not a tree");
}

// The joint urdfdom read, between links `parent` and `child` (indices of the robot's links);
// its dof_index is left for the robot to give.
Joint jointOf(const UrdfText& u, const urdf::Joint& uj, int parent, int child) {
  Joint joint;
  joint.name = uj.name;
  joint.child_link = child;
  joint.parent_link = parent;
  joint.origin = toIsometry(uj.parent_to_joint_origin_transform);
  const int line = u.lineOf(uj.name);
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      joint.type = JointType::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = JointType::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.type = JointType::Prismatic;
      break;
    case urdf::Joint::FIXED:
      joint.type = JointType::Fixed;
      break;
    default:
      u.fail(line, "joint '" + uj.name +
                       "': unsupported joint type (only revolute, continuous, prismatic and "
                       "fixed are supported)");
  }
  if (uj.mimic)
    u.fail(line, "joint '" + uj.name + "': mimic joints are not supported");
  if (joint.type != JointType::Fixed) {
    Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (axis.norm() < 1e-9)
      u.fail(line, "joint '" + uj.name + "': zero axis");
    joint.axis = axis.normalized();
  }
  if (joint.type == JointType::Continuous) {
    joint.lower = -std::numeric_limits<double>::infinity();
    joint.upper = std::numeric_limits<double>::infinity();
  } else if (joint.type != JointType::Fixed) {
    if (!uj.limits)
      u.fail(line, "joint '" + uj.name + "': missing <limit>");
    joint.lower = uj.limits->lower;
    joint.upper = uj.limits->upper;
    if (!(joint.lower < joint.upper))
      u.fail(line, "joint '" + uj.name + "': lower limit " + std::to_string(joint.lower) +
                       " is not below upper limit " + std::to_string(joint.upper));
  }
  return joint;
}

// The line of link `link`'s mesh `uri` (its first mention after the link's element begins).
int lineOfMesh(const UrdfText& u, const std::string& link, const std::string& uri) {
  const int link_line = u.lineOf(link);
  std::size_t pos = 0;
  while ((pos = u.text.find(uri, pos)) != std::string::npos) {
    const int line = lineOfOffset(u.text, pos);
    if (line >= link_line)
      return line;
    pos += uri.size();
  }
  return link_line;
}

// The mesh a <mesh> element names, resolved, read and scaled; an error at its line if any of
// that fails.
void readMesh(const UrdfText& u, const urdf::Mesh& m, const std::string& link, CollisionShape& s) {
  const int line = lineOfMesh(u, link, m.filename);
  const std::string where = "link '" + link + "': ";
  const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
  if (!(scale.array() > 0).all() || !scale.allFinite())
    u.fail(line, where + "mesh '" + m.filename + "': its scale must be positive");
  const std::string folder = std::filesystem::path(u.file).parent_path().string();
  try {
    const std::string file = resolveMeshUri(m.filename, folder);
    TriangleMesh mesh = readMeshFile(file, scale);
    s.mesh = std::make_shared<const MeshShape>(makeMeshShape(std::move(mesh), m.filename, file));
  } catch (const util::InputError& e) {
    u.fail(line, where + e.message());
  } catch (const std::invalid_argument& e) {
    u.fail(line, where + "mesh '" + m.filename + "': " + e.what());
  }
  s.kind = CollisionShape::Kind::Mesh;
  s.size = s.mesh->hull.mesh.bounds().sizes();
  if (!CollisionShape::admissibleSize(2 * s.mesh->inner_radius) ||
      !CollisionShape::admissibleSize(s.size.maxCoeff()))
    u.fail(line, where + "mesh '" + m.filename + "': its hull must be from 0.001 (thinnest) to " +
                     "1000 m (widest)");
}

// A collision shape of link `link`: a box, a cylinder, a sphere or a mesh of admissible size.
CollisionShape shapeOf(const UrdfText& u, const urdf::Collision& c, const std::string& link) {
  CollisionShape s;
  s.origin = toIsometry(c.origin);
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = CollisionShape::Kind::Box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = CollisionShape::Kind::Cylinder;
      s.size = Eigen::Vector3d(y.radius, y.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& p = static_cast<const urdf::Sphere&>(*c.geometry);
      s.kind = CollisionShape::Kind::Sphere;
      s.size = Eigen::Vector3d(p.radius, 0.0, 0.0);
      break;
    }
    case urdf::Geometry::MESH:
      readMesh(u, static_cast<const urdf::Mesh&>(*c.geometry), link, s);
      return s;
    default:
      u.fail(u.lineOf(link), "link '" + link +
                                 "': only box, cylinder, sphere and mesh collision shapes are "
                                 "supported");
  }
  const int dims = s.kind == CollisionShape::Kind::Box        ? 3
                   : s.kind == CollisionShape::Kind::Cylinder ? 2
                                                              : 1;
  for (int k = 0; k < dims; ++k)
    if (!CollisionShape::admissibleSize(s.size[k]))
      u.fail(u.lineOf(link),
             "link '" + link + "': a collision shape's sizes must be from 0.001 to 1000 m");
  return s;
}

// The links below `link` as the depth-first stack takes them: last in the file first, so that
// the first is visited first. urdfdom orders children by joint name; file order makes q follow
// the file.
std::vector<urdf::LinkConstSharedPtr> childrenForTheStack(const UrdfText& u,
                                                          const urdf::Link& link) {
  std::vector<std::pair<int, urdf::LinkConstSharedPtr>> children;
  for (const urdf::LinkSharedPtr& c : link.child_links)
    children.emplace_back(u.lineOf(c->parent_joint->name), c);
  std::sort(children.begin(), children.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<urdf::LinkConstSharedPtr> out;
  for (const auto& c : children)
    out.push_back(c.second);
  return out;
}

// The moving joints' coordinates from the root to each link, root first.
std::vector<std::vector<int>> ancestorDofsOf(const std::vector<Link>& links,
                                             const std::vector<Joint>& joints) {
  std::vector<std::vector<int>> out(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    if (l.parent_link >= 0) {
      out[i] = out[l.parent_link];
      const Joint& j = joints[l.parent_joint];
      if (j.dof_index >= 0)
        out[i].push_back(j.dof_index);
    }
  }
  return out;
}

}  // namespace

RobotModel RobotModel::fromFile(const std::string& path) {
  return fromString(util::readFile(path), path);
}

RobotModel RobotModel::fromString(const std::string& text, const std::string& file_name) {
  const UrdfText u{text, file_name};
  checkUtf8Text(u);
  checkNestingDepth(u);
  checkXml(u);
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(u);
  checkOneParentEach(u, *model);
  checkAllReachable(u, *model);

  RobotModel robot;
  robot.name_ = model->getName();
  robot.file_name_ = file_name;
  // Depth-first from the root, so that every link comes after its parent.
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr ul = stack.back();
    stack.pop_back();
    Link link;
    link.name = ul->name;
    if (ul->parent_joint) {
      Joint joint =
          jointOf(u, *ul->parent_joint, robot.linkIndex(ul->parent_joint->parent_link_name),
                  static_cast<int>(robot.links_.size()));
      if (joint.type != JointType::Fixed) {
        joint.dof_index = static_cast<int>(robot.dof_joints_.size());
        robot.dof_joints_.push_back(static_cast<int>(robot.joints_.size()));
      }
      link.parent_joint = static_cast<int>(robot.joints_.size());
      link.parent_link = joint.parent_link;
      robot.joints_.push_back(joint);
    }
    for (const urdf::CollisionSharedPtr& c : ul->collision_array)
      if (c && c->geometry)
        link.shapes.push_back(shapeOf(u, *c, ul->name));
    robot.links_.push_back(link);
    for (const urdf::LinkConstSharedPtr& c : childrenForTheStack(u, *ul))
      stack.push_back(c);
  }
  robot.ancestor_dofs_ = ancestorDofsOf(robot.links_, robot.joints_);
  return robot;
}

std::vector<std::string> RobotModel::dofNames() const {
  std::vector<std::string> names;
  for (int j : dof_joints_)
    names.push_back(joints_[j].name);
  return names;
}

bool RobotModel::hasLink(const std::string& name) const {
  return std::any_of(links_.begin(), links_.end(), [&](const Link& l) { return l.name == name; });
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name)
      return static_cast<int>(i);
  throw util::InputError(util::SourceLocation{file_name_, 0, 0},
                         "robot '" + name_ + "' has no link '" + name + "'");
}

int RobotModel::dofIndex(const std::string& joint_name) const {
  for (std::size_t i = 0; i < dof_joints_.size(); ++i)
    if (joints_[dof_joints_[i]].name == joint_name)
      return static_cast<int>(i);
  throw util::InputError(util::SourceLocation{file_name_, 0, 0},
                         "robot '" + name_ + "' has no moving joint '" + joint_name + "'");
}

Eigen::VectorXd RobotModel::lowerLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i)
    v[i] = dofJoint(i).lower;
  return v;
}

Eigen::VectorXd RobotModel::upperLimits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i)
    v[i] = dofJoint(i).upper;
  return v;
}

double boundingRadius(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
      return 0.5 * shape.size.norm();
    case CollisionShape::Kind::Cylinder:
      return std::hypot(shape.size.x(), 0.5 * shape.size.y());
    case CollisionShape::Kind::Mesh:
      return shape.mesh->hull.radius();
    case CollisionShape::Kind::Sphere:
      break;
  }
  return shape.size.x();
}

}  // namespace nidplan::motion
