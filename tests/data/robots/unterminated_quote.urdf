<?xml version="1.0"?>
<robot name="quote">
  <link name="base"/>
  <link name="l1>
  </link>
</robot>
