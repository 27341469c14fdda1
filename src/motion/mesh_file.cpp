#include "nidplan/motion/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <utility>

#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace fs = std::filesystem;

namespace {

void addNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             const Eigen::Vector3d& scale, TriangleMesh& out) {
  const aiMatrix4x4 world = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = world * mesh.mVertices[v];
      out.vertices.push_back(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 3)  // points and lines enclose nothing
        out.triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                                 first + static_cast<int>(face.mIndices[1]),
                                 first + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    addNode(scene, *node.mChildren[c], world, scale, out);
}

std::mutex& pathMutex() {
  static std::mutex m;
  return m;
}

std::vector<std::string>& setFolders() {
  static std::vector<std::string> folders;
  return folders;
}

// The name in a package.xml's <name> element, or "".
std::string packageXmlName(const fs::path& folder) {
  std::ifstream in(folder / "package.xml");
  if (!in)
    return "";
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t open = s.find("<name>");
  const std::size_t close = s.find("</name>", open);
  if (open == std::string::npos || close == std::string::npos)
    return "";
  std::string name = s.substr(open + 6, close - open - 6);
  const auto blank = [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; };
  while (!name.empty() && blank(name.back()))
    name.pop_back();
  while (!name.empty() && blank(name.front()))
    name.erase(name.begin());
  return name;
}

// A package NAME under `root` as rospack finds it: a folder whose package.xml names it, or
// one named so; the root itself first, then its subfolders a few levels down.
std::string findPackage(const fs::path& root, const std::string& name, int depth) {
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    return "";
  if (packageXmlName(root) == name || (root.filename() == name && depth == 0))
    return root.string();
  if (fs::is_directory(root / name, ec))
    return (root / name).string();
  if (depth >= 3)
    return "";
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    const std::string base = e.path().filename().string();
    if (base.empty() || base[0] == '.' || !e.is_directory(ec))
      continue;
    if (packageXmlName(e.path()) == name)
      return e.path().string();
    const std::string deeper = findPackage(e.path(), name, depth + 1);
    if (!deeper.empty())
      return deeper;
  }
  return "";
}

}  // namespace

TriangleMesh readMeshFile(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw util::InputError("mesh file '" + path +
                           "': " + (fs::exists(path, ec) ? "not a file" : "no such file"));
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw util::InputError("mesh file '" + path +
                           "': cannot be read: " + importer.GetErrorString());
  TriangleMesh mesh;
  addNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
  if (mesh.triangles.empty())
    throw util::InputError("mesh file '" + path + "': holds no triangle");
  return mesh;
}

void setPackagePath(std::vector<std::string> folders) {
  std::lock_guard<std::mutex> lock(pathMutex());
  setFolders() = std::move(folders);
}

std::vector<std::string> packagePath(bool with_environment) {
  std::lock_guard<std::mutex> lock(pathMutex());
  std::vector<std::string> out = setFolders();
  const char* ros = with_environment ? std::getenv("ROS_PACKAGE_PATH") : nullptr;
  if (ros != nullptr) {
    std::stringstream in(ros);
    for (std::string f; std::getline(in, f, ':');)
      if (!f.empty())
        out.push_back(f);
  }
  return out;
}

std::string resolveMeshUri(const std::string& uri, const std::string& robot_folder) {
  const std::string package = "package://", file = "file://";
  if (uri.compare(0, package.size(), package) == 0) {
    const std::string rest = uri.substr(package.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (name.empty() || inside.empty())
      throw util::InputError("mesh '" + uri + "': a package URI is package://NAME/PATH");
    const std::vector<std::string> folders = packagePath();
    for (const std::string& root : folders) {
      const std::string found = findPackage(root, name, 0);
      if (!found.empty())
        return (fs::path(found) / inside).string();
    }
    std::string searched;
    for (const std::string& f : folders)
      searched += (searched.empty() ? "" : ", ") + f;
    throw util::InputError("mesh '" + uri + "': no package '" + name + "' in the package path (" +
                           (searched.empty() ? std::string("empty") : searched) +
                           "; give --package-path DIR or set ROS_PACKAGE_PATH)");
  }
  if (uri.compare(0, file.size(), file) == 0)
    return uri.substr(file.size());
  if (uri.find("://") != std::string::npos)
    throw util::InputError("mesh '" + uri +
                           "': only package://, file:// and plain paths are supported");
  const fs::path p(uri);
  return p.is_absolute() ? uri : (fs::path(robot_folder) / p).string();
}

}  // namespace nidplan::motion
