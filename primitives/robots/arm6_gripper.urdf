<?xml version="1.0"?>
<!-- arm6_gripper: a 6-joint arm with a parallel two-finger gripper, every link a mesh
     (docs/robots.md). The meshes are nidplan's own, written by tools/make-meshes into
     arm6_gripper/meshes/ beside this file (STL, and the palm as COLLADA). Joints: j1 about z
     at the base, j2 and j3 (shoulder and elbow) about y, j4 about z, j5 about y, j6 about z;
     0.15 m base to shoulder, 0.35 m upper arm, 0.30 m forearm, 0.16 m wrist. The gripper: the
     palm (5 x 13 x 4 cm) on the flange, two fingers 7 cm long sliding along the palm's y axis,
     each 0 to 6 cm from the middle (finger_left, finger_right); the grasp centre 4 cm beyond the
     palm, between the finger pads. -->
<robot name="arm6_gripper">
  <link name="base_link">
    <collision><geometry><mesh filename="arm6_gripper/meshes/base.stl"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder">
    <collision><geometry><mesh filename="arm6_gripper/meshes/shoulder.stl"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision><geometry><mesh filename="arm6_gripper/meshes/upper_arm.stl"/></geometry></collision>
  </link>
  <joint name="j3" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision><geometry><mesh filename="arm6_gripper/meshes/forearm.stl"/></geometry></collision>
  </link>
  <joint name="j4" type="revolute">
    <parent link="forearm"/>
    <child link="wrist1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <link name="wrist1">
    <collision><geometry><mesh filename="arm6_gripper/meshes/wrist1.stl"/></geometry></collision>
  </link>
  <joint name="j5" type="revolute">
    <parent link="wrist1"/>
    <child link="wrist2"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="2"/>
  </joint>
  <link name="wrist2">
    <collision><geometry><mesh filename="arm6_gripper/meshes/wrist2.stl"/></geometry></collision>
  </link>
  <joint name="j6" type="revolute">
    <parent link="wrist2"/>
    <child link="flange"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <link name="flange">
    <collision><geometry><mesh filename="arm6_gripper/meshes/flange.stl"/></geometry></collision>
  </link>
  <joint name="flange_palm" type="fixed">
    <parent link="flange"/>
    <child link="palm"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="palm">
    <collision><geometry><mesh filename="arm6_gripper/meshes/palm.dae"/></geometry></collision>
  </link>
  <joint name="finger_left" type="prismatic">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.06" effort="50" velocity="0.1"/>
  </joint>
  <link name="left_finger">
    <collision><geometry><mesh filename="arm6_gripper/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="finger_right" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.04" rpy="0 0 3.141593"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.06" effort="50" velocity="0.1"/>
  </joint>
  <link name="right_finger">
    <collision><geometry><mesh filename="arm6_gripper/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="palm_grasp_center" type="fixed">
    <parent link="palm"/>
    <child link="grasp_center"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="grasp_center"/>
</robot>
