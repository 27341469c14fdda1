// Meshes read with assimp: STL and COLLADA of known volume and bounds, the URDF's scale, the
// convex hull of a mesh that is not convex, and the errors of files that are not meshes.

#include "nidplan/motion/mesh_file.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kMeshes = std::string(NIDPLAN_TEST_DATA) + "/meshes/";
const Eigen::Vector3d kOne = Eigen::Vector3d::Ones();

void expectBounds(const TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  EXPECT_LT((m.bounds().min() - lo).norm(), 1e-6) << m.bounds().min().transpose();
  EXPECT_LT((m.bounds().max() - hi).norm(), 1e-6) << m.bounds().max().transpose();
}

TEST(MeshFile, ReadsABinaryStlOfKnownVolumeAndBounds) {
  const TriangleMesh m = readMeshFile(kMeshes + "box_10x20x30cm.stl", kOne);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 24u);  // joined within each face (the faces differ in normal)
  EXPECT_NEAR(m.volume(), 0.1 * 0.2 * 0.3, 1e-8);  // positive: wound outwards
  expectBounds(m, Eigen::Vector3d(-0.05, -0.1, -0.15), Eigen::Vector3d(0.05, 0.1, 0.15));
}

TEST(MeshFile, ReadsColladaPlacedByItsNode) {
  const TriangleMesh m = readMeshFile(kMeshes + "box_4x6x10cm.dae", kOne);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(m.volume(), 0.04 * 0.06 * 0.1, 1e-8);
  // the node's matrix lifts the box by 5 cm; Z_UP is kept as it is
  expectBounds(m, Eigen::Vector3d(-0.02, -0.03, 0.0), Eigen::Vector3d(0.02, 0.03, 0.1));
}

TEST(MeshFile, ColladaUnitsAreMetres) {
  const TriangleMesh m = readMeshFile(kMeshes + "box_4x6x10cm_in_mm.dae", kOne);
  EXPECT_NEAR(m.volume(), 0.04 * 0.06 * 0.1, 1e-8);
  expectBounds(m, Eigen::Vector3d(-0.02, -0.03, 0.0), Eigen::Vector3d(0.02, 0.03, 0.1));
}

TEST(MeshFile, AppliesTheScalePerAxis) {
  const TriangleMesh m = readMeshFile(kMeshes + "box_10x20x30cm.stl", {2.0, 1.0, 0.5});
  EXPECT_NEAR(m.volume(), 0.1 * 0.2 * 0.3, 1e-8);
  expectBounds(m, Eigen::Vector3d(-0.1, -0.1, -0.075), Eigen::Vector3d(0.1, 0.1, 0.075));
}

TEST(MeshFile, TheHullOfAnLHoldsItsNotch) {
  const MeshShape s = makeMeshShape(readMeshFile(kMeshes + "ell.stl", kOne), "ell.stl", "ell.stl");
  EXPECT_NEAR(s.mesh.volume(), 0.3 * 0.1 * 0.1 + 0.1 * 0.1 * 0.2, 1e-8);
  // in the x-z plane the hull is the pentagon (-5,-5) (25,-5) (25,5) (5,25) (-5,25) cm:
  // 700 cm^2 deep 10 cm
  EXPECT_NEAR(s.hull.mesh.volume(), 0.07 * 0.1, 1e-8);
  // the notch's corner (10, 0, 10) cm is inside the hull: 5 cm from its sides at y = +-5 cm,
  // 5 sqrt(2) cm from its slope
  EXPECT_NEAR(s.hull.signedDistance({0.1, 0.0, 0.1}), -0.05, 1e-9);
  EXPECT_NEAR(s.hull.signedDistance({0.1, 0.04, 0.1}), -0.01, 1e-9);
  EXPECT_NEAR(s.hull.signedDistance({0.35, 0.0, 0.0}), 0.1, 1e-9);                // beyond a face
  EXPECT_NEAR(s.hull.signedDistance({0.35, 0.15, 0.15}), std::sqrt(0.03), 1e-9);  // an edge
  EXPECT_NEAR(s.inner_radius, 0.05, 0.01);  // the arms are 10 cm thick
}

TEST(MeshFile, RefusesFilesThatAreNotMeshes) {
  try {
    readMeshFile(kMeshes + "no_such.stl", kOne);
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("no_such.stl': no such file"), std::string::npos) << e.what();
  }
  try {
    readMeshFile(kMeshes + "not_a_mesh.stl", kOne);
    FAIL();
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("not_a_mesh.stl': cannot be read"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readMeshFile(kMeshes, kOne), util::InputError);  // a folder
}

TEST(MeshFile, AHullNeedsAVolume) {
  std::vector<Eigen::Vector3d> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_THROW(convexHull(flat), std::invalid_argument);
  EXPECT_THROW(convexHull({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}), std::invalid_argument);
  // a cube's corners and its inner points: the 8 corners remain, 12 triangles
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i)
    points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 0.5);
  points.emplace_back(0.2, 0.7, 0.1);
  const ConvexHull h = convexHull(points);
  EXPECT_EQ(h.mesh.vertices.size(), 8u);
  EXPECT_NEAR(h.mesh.volume(), 1.0, 1e-12);
}

}  // namespace
}  // namespace nidplan::motion
