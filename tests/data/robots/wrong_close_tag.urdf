<?xml version="1.0"?>
<robot name="wrong_close">
  <link name="base">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </geometry>
  </link>
</robot>
