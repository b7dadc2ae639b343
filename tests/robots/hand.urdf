<?xml version="1.0" ?>
<!--
  Test hand for constrained-statics: a palm with three fingers (thumb, index, middle), each
  with a revolute abduction joint (z) and a revolute flexion joint (y), and a massless
  fingertip link on a fixed joint. Made-up dimensions and masses. No mimic joints.
  Coordinates (depth-first, document order): thumb_abduct, thumb_flex, index_abduct,
  index_flex, middle_abduct, middle_flex (6).
-->
<robot name="hand">
  <link name="palm">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="thumb_abduct" type="revolute">
    <origin xyz="0.03 -0.04 0.02" rpy="0.0 0.6 -0.8"/>
    <parent link="palm"/>
    <child link="thumb_proximal"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="3.0"/>
  </joint>
  <link name="thumb_proximal">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>
  <joint name="thumb_flex" type="revolute">
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="1.6" effort="2" velocity="3.0"/>
  </joint>
  <link name="thumb_distal">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5e-07" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <origin xyz="0.035 0 0" rpy="0 0 0"/>
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
  </joint>
  <link name="thumb_tip"/>
  <joint name="index_abduct" type="revolute">
    <origin xyz="0.08 -0.02 0.0" rpy="0 0 0"/>
    <parent link="palm"/>
    <child link="index_proximal"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="3.0"/>
  </joint>
  <link name="index_proximal">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>
  <joint name="index_flex" type="revolute">
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <parent link="index_proximal"/>
    <child link="index_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="1.6" effort="2" velocity="3.0"/>
  </joint>
  <link name="index_distal">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5e-07" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <origin xyz="0.035 0 0" rpy="0 0 0"/>
    <parent link="index_distal"/>
    <child link="index_tip"/>
  </joint>
  <link name="index_tip"/>
  <joint name="middle_abduct" type="revolute">
    <origin xyz="0.08 0.025 0.0" rpy="0 0 0.15"/>
    <parent link="palm"/>
    <child link="middle_proximal"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="3.0"/>
  </joint>
  <link name="middle_proximal">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>
  <joint name="middle_flex" type="revolute">
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <parent link="middle_proximal"/>
    <child link="middle_distal"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="1.6" effort="2" velocity="3.0"/>
  </joint>
  <link name="middle_distal">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="5e-07" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <origin xyz="0.035 0 0" rpy="0 0 0"/>
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
  </joint>
  <link name="middle_tip"/>
</robot>
