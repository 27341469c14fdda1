<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <link name="x"/>
  <joint name="jx" type="fixed">
    <parent link="a"/>
    <child link="x"/>
  </joint>
  <link name="a"/>
  <joint name="j1" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="b"/>
  <joint name="j2" type="revolute">
    <parent link="b"/>
    <child link="a"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
</robot>
