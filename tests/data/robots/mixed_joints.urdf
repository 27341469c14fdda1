<?xml version="1.0"?>
<!-- Valid: one joint of each supported type, axes not along a coordinate axis. -->
<robot name="mixed">
  <link name="base"/>
  <joint name="j_rev" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="l1"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.05 0.05 0.2"/></geometry></collision></link>
  <joint name="j_pri" type="prismatic">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0.1 0.2" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <link name="l2"/>
  <joint name="j_con" type="continuous">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.2 0 0.1" rpy="0 0 0"/>
    <axis xyz="0.48 0.6 0.64"/>

  </joint>
  <link name="l3"/>
  <joint name="j_fix" type="fixed">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0 0.15 0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>

  </joint>
  <link name="l4"/>
  <joint name="j_rev2" type="revolute">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0.1 0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="l5"/>
</robot>
