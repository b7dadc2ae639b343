<?xml version="1.0" ?>
<!--
  Test robot for constrained-statics exercising every joint feature the statics code reads:
  - continuous joint (j_cont), prismatic joints (j_slide, j_side_slide),
  - a fixed joint whose child carries mass (j_weld -> link_c, to exercise fixed-joint merging),
  - a revolute joint with a non-unit, non-axis-aligned axis (j_tilt, axis "1 1 0"),
  - origins with general rpy,
  - a mimic joint with multiplier -0.5 and offset 0.1 (j_follow mimics j_tilt),
  - links without <inertial> (link_side, link_tip: massless),
  - a second branch from the base.
  Made-up dimensions and masses.
  Coordinates (depth-first, document order): j_cont, j_slide, j_tilt, j_side, j_side_slide (5).
-->
<robot name="mixed_joints">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j_cont" type="continuous">
    <origin xyz="0 0 0.2" rpy="0.1 -0.2 0.3"/>
    <parent link="base"/>
    <child link="link_a"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="3.0"/>
  </joint>
  <link name="link_a">
    <inertial>
      <origin xyz="0.1 0 0.05" rpy="0.2 0.1 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="j_slide" type="prismatic">
    <origin xyz="0.3 0 0.02" rpy="0.5 0.2 -0.4"/>
    <parent link="link_a"/>
    <child link="link_b"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.3" effort="100" velocity="0.5"/>
  </joint>
  <link name="link_b">
    <inertial>
      <origin xyz="0 0.02 0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="j_weld" type="fixed">
    <origin xyz="0.05 0.02 0.1" rpy="0.3 0.4 0.5"/>
    <parent link="link_b"/>
    <child link="link_c"/>
  </joint>
  <link name="link_c">
    <inertial>
      <origin xyz="0.02 0 0.03" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="j_tilt" type="revolute">
    <origin xyz="0.2 0 0" rpy="-0.3 0.7 0.2"/>
    <parent link="link_c"/>
    <child link="link_d"/>
    <axis xyz="1 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="2.0"/>
  </joint>
  <link name="link_d">
    <inertial>
      <origin xyz="0.1 0.05 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="j_follow" type="revolute">
    <origin xyz="0.15 0 0" rpy="0 0 0.6"/>
    <parent link="link_d"/>
    <child link="link_e"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="30" velocity="2.0"/>
    <mimic joint="j_tilt" multiplier="-0.5" offset="0.1"/>
  </joint>
  <link name="link_e">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="j_end" type="fixed">
    <origin xyz="0.1 0 0" rpy="0 -0.5 0"/>
    <parent link="link_e"/>
    <child link="link_tip"/>
  </joint>
  <link name="link_tip"/>
  <joint name="j_side" type="revolute">
    <origin xyz="0 0.15 0.1" rpy="-0.4 0 0"/>
    <parent link="base"/>
    <child link="link_side"/>
    <axis xyz="0 -1 1"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="2.0"/>
  </joint>
  <link name="link_side"/>
  <joint name="j_side_slide" type="prismatic">
    <origin xyz="0 0.1 0" rpy="0 0 0"/>
    <parent link="link_side"/>
    <child link="link_g"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.1" effort="50" velocity="0.5"/>
  </joint>
  <link name="link_g">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
</robot>
