<?xml version="1.0"?>
<robot name="unreadable_radius">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="l1">
    <collision>
      <geometry><cylinder radius="abc" length="0.2"/></geometry>
    </collision>
  </link>
</robot>
