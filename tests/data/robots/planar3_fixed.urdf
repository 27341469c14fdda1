<?xml version="1.0"?>
<!-- A planar arm of three revolute joints about z, for fast tests. Links lie along x. -->
<robot name="planar3">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.05"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="fixed">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="100" velocity="2"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry>
    </collision>
  </link>
  <joint name="j2" type="fixed">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6180" upper="2.6180" effort="100" velocity="2"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.2 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.03" length="0.4"/></geometry>
    </collision>
  </link>
  <joint name="j3" type="fixed">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6180" upper="2.6180" effort="100" velocity="2"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.025" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="link3"/>
    <child link="tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
</robot>
