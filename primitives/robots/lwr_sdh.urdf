<?xml version="1.0"?>
<!-- A 7-joint lightweight arm of the KUKA/DLR LWR type with a three-finger hand of the Schunk SDH
     type (7 hand joints), as the robot of Orthey 2012 (figures 1.1, 4.6). Offsets from the public
     LWR 4 data: base to shoulder 0.31 m, shoulder to elbow 0.40 m, elbow to wrist 0.39 m, wrist
     to flange 0.078 m. Collision shapes are primitives only (cylinders, boxes, spheres).
     The hand: palm 0.1 m across; the knuckle joint turns the plate carrying fingers 1 and 2 about
     the palm axis (a simplification of the SDH, whose two fingers turn about their own axes);
     finger 3 (the thumb) sits on the palm. Proximal 0.086 m, distal 0.069 m. At knuckle 0,
     fingers 1 and 2 face the thumb side by side, closing towards it in parallel: the SDH's
     cylindrical grasp. (A fixed 120 degree tripod cannot open wide enough for a 3 cm cylinder
     across the palm: its fingers 1 and 2 would reach past the cylinder's ends or hit the table.)
     grasp_center: the point between the finger tips, in front of the palm (thesis figure 4.6). -->
<robot name="lwr_sdh">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="a1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="100" velocity="2"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="100" velocity="2"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.068"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="100" velocity="2"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="100" velocity="2"/>
  </joint>
  <link name="link4">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="a5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="100" velocity="2"/>
  </joint>
  <link name="link5">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="100" velocity="2"/>
  </joint>
  <link name="link6">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="a7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="100" velocity="2"/>
  </joint>
  <link name="link7">
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="flange_palm" type="fixed">
    <parent link="link7"/>
    <child link="palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="knuckle" type="revolute">
    <parent link="palm"/>
    <child link="knuckle_plate"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="knuckle_plate">
  </link>
  <joint name="finger1_proximal_joint" type="revolute">
    <parent link="knuckle_plate"/>
    <child link="finger1_proximal"/>
    <origin xyz="0.0165 0.0286 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger1_proximal">
    <collision>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.086"/></geometry>
    </collision>
  </link>
  <joint name="finger1_distal_joint" type="revolute">
    <parent link="finger1_proximal"/>
    <child link="finger1_distal"/>
    <origin xyz="0 0 0.086" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger1_distal">
    <collision>
      <origin xyz="0 0 0.0345" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.069"/></geometry>
    </collision>
  </link>
  <joint name="finger2_proximal_joint" type="revolute">
    <parent link="knuckle_plate"/>
    <child link="finger2_proximal"/>
    <origin xyz="0.0165 -0.0286 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger2_proximal">
    <collision>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.086"/></geometry>
    </collision>
  </link>
  <joint name="finger2_distal_joint" type="revolute">
    <parent link="finger2_proximal"/>
    <child link="finger2_distal"/>
    <origin xyz="0 0 0.086" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger2_distal">
    <collision>
      <origin xyz="0 0 0.0345" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.069"/></geometry>
    </collision>
  </link>
  <joint name="finger3_proximal_joint" type="revolute">
    <parent link="palm"/>
    <child link="finger3_proximal"/>
    <origin xyz="-0.0330 0.0000 0.07" rpy="0 0 3.141593"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger3_proximal">
    <collision>
      <origin xyz="0 0 0.043" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.086"/></geometry>
    </collision>
  </link>
  <joint name="finger3_distal_joint" type="revolute">
    <parent link="finger3_proximal"/>
    <child link="finger3_distal"/>
    <origin xyz="0 0 0.086" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="2"/>
  </joint>
  <link name="finger3_distal">
    <collision>
      <origin xyz="0 0 0.0345" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.069"/></geometry>
    </collision>
  </link>
  <joint name="grasp_center_joint" type="fixed">
    <parent link="palm"/>
    <child link="grasp_center"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
  </joint>
  <link name="grasp_center">
  </link>
</robot>
