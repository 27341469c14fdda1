<?xml version="1.0"?>
<!-- A ROS-style package for the package:// tests (tests/motion/mesh_paths_test.cpp). -->
<package format="2">
  <name>nidplan_test_meshes</name>
  <version>0.1.0</version>
  <description>Meshes for nidplan's tests</description>
  <maintainer email="nidplan@example.org">nidplan</maintainer>
  <license>MIT</license>
</package>
