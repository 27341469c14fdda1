<?xml version="1.0"?>
<robot name="ends_inside">
  <link name="base"/>
  <link name="l1">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </visual>
