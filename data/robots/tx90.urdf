<?xml version="1.0"?>
<!--
  Staubli TX90, written for uvs from the published figures in docs/tx90.md (ROS-Industrial
  staubli_tx90_support tx90_macro.xacro; limits from the TX series 90 instruction manual D28082904C).
  Zero pose = "candle" (every link pointing up +z); at q = 0 the flange is at (0.05, 0.05, 1.428) m.
  Singular at q3 = 0 (elbow) and q5 = 0 (wrist).

  Collision geometry: one capsule per link. URDF 1.0 has no capsule, and urdfdom (ROS, Pinocchio)
  rejects the <capsule> extension, so each is written as a <cylinder>; uvs reads a collision
  <cylinder radius="r" length="L"> as the capsule of the same axis, radius and segment length L, which
  contains the cylinder (conservative), and reads <capsule> as such.
  Segment ends follow the kinematic offsets of each link (the link's own joint to the
  next joint); radii are a judgement from the arm's proportions (housings about 0.2-0.28 m across at the
  shoulder and upper arm, narrowing to the 0.08 m flange), chosen to over- rather than under-cover the
  real housings. They are not fitted to CAD meshes; enlarge them if your safety case needs a margin.

  Inertia: masses are the published CAD masses. Each inertia tensor is approximated as a solid cylinder
  of the link's mass whose radius and length are those of the link's capsule (length = segment + 2 r),
  about the capsule centre, axes aligned with the capsule axis.
-->
<robot name="staubli_tx90">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <mass value="10.73"/>
      <inertia ixx="0.225688" ixy="0" ixz="0" iyy="0.225688" iyz="0" izz="0.105154"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.14" length="0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.14" length="0.16"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0.025 0 -0.08" rpy="0 0.302885 0"/>
      <mass value="16.93"/>
      <inertia ixx="0.329525" ixy="0" ixz="0" iyy="0.329525" iyz="0" izz="0.143059"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 -0.08" rpy="0 0.302885 0"/>
      <geometry><cylinder radius="0.13" length="0.167631"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 -0.08" rpy="0 0.302885 0"/>
      <geometry><cylinder radius="0.13" length="0.167631"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0.025 0.2125" rpy="0 0 0"/>
      <mass value="12.99"/>
      <inertia ixx="0.489642" ixy="0" ixz="0" iyy="0.489642" iyz="0" izz="0.0785895"/>
    </inertial>
    <visual>
      <origin xyz="0 0.025 0.2125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.425"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.025 0.2125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.425"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="7.5"/>
      <inertia ixx="0.075" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.0375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <mass value="4.54"/>
      <inertia ixx="0.0639289" ixy="0" ixz="0" iyy="0.0639289" iyz="0" izz="0.0127687"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.24"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.24"/></geometry>
    </collision>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
      <mass value="0.569"/>
      <inertia ixx="0.00356455" ixy="0" ixz="0" iyy="0.00356455" iyz="0" izz="0.00120201"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 -0.0175" rpy="0 0 0"/>
      <mass value="0.031"/>
      <inertia ixx="4.65646e-05" ixy="0" ixz="0" iyy="4.65646e-05" iyz="0" izz="2.48e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.035"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.035"/></geometry>
    </collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.478" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -180 / 180 deg, 400 deg/s, 318 N m -->
    <limit lower="-3.141592654" upper="3.141592654" velocity="6.981317008" effort="318"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -130 / 147.5 deg, 400 deg/s, 166 N m -->
    <limit lower="-2.268928028" upper="2.574360647" velocity="6.981317008" effort="166"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0.05 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -145 / 145 deg, 430 deg/s, 76 N m -->
    <limit lower="-2.530727415" upper="2.530727415" velocity="7.504915784" effort="76"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -270 / 270 deg, 540 deg/s, 34 N m -->
    <limit lower="-4.712388980" upper="4.712388980" velocity="9.424777961" effort="34"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -115 / 140 deg, 475 deg/s, 29 N m -->
    <limit lower="-2.007128640" upper="2.443460953" velocity="8.290313947" effort="29"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -270 / 270 deg, 760 deg/s, 11 N m -->
    <limit lower="-4.712388980" upper="4.712388980" velocity="13.264502315" effort="11"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_fixed" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
