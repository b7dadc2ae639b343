<?xml version="1.0" ?>
<!--
  Branched test robot for constrained-statics: a base, a torso on a revolute waist, and two
  3-DOF arms with different joint axes, each ending in a tool link on a fixed joint.
  Made-up but physically plausible dimensions and masses. No mimic joints.
  Coordinates (depth-first, document order): waist_joint, left_shoulder_yaw,
  left_shoulder_pitch, left_elbow, right_shoulder_roll, right_shoulder_pitch,
  right_elbow (7).
-->
<robot name="torso_two_arms">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/>
    </inertial>
  </link>
  <joint name="waist_joint" type="revolute">
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="torso"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="1.0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0.02 0 0.25" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.15" ixy="0" ixz="0.01" iyy="0.14" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <!-- Left arm: yaw (z), pitch (y), elbow pitch (y). -->
  <joint name="left_shoulder_yaw" type="revolute">
    <origin xyz="0 0.2 0.45" rpy="0 0 0.2"/>
    <parent link="torso"/>
    <child link="left_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2.0"/>
  </joint>
  <link name="left_shoulder">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="left_shoulder_pitch" type="revolute">
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <parent link="left_shoulder"/>
    <child link="left_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2.0"/>
  </joint>
  <link name="left_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.015" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="left_elbow" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <parent link="left_upper_arm"/>
    <child link="left_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.1" effort="30" velocity="2.0"/>
  </joint>
  <link name="left_forearm">
    <inertial>
      <origin xyz="0.01 0 -0.12" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="left_tool_joint" type="fixed">
    <origin xyz="0 0 -0.27" rpy="3.141592653589793 0 0"/>
    <parent link="left_forearm"/>
    <child link="left_tool"/>
  </joint>
  <link name="left_tool">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <!-- Right arm: roll (x), pitch (-y, tilted mount), elbow about a tilted axis. -->
  <joint name="right_shoulder_roll" type="revolute">
    <origin xyz="0 -0.2 0.45" rpy="0.3 0 -0.2"/>
    <parent link="torso"/>
    <child link="right_shoulder"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2.0"/>
  </joint>
  <link name="right_shoulder">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.08 0" rpy="0 0.1 0"/>
    <parent link="right_shoulder"/>
    <child link="right_upper_arm"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2.0"/>
  </joint>
  <link name="right_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="right_elbow" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0.5"/>
    <parent link="right_upper_arm"/>
    <child link="right_forearm"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2.0"/>
  </joint>
  <link name="right_forearm">
    <inertial>
      <origin xyz="0 -0.01 -0.13" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.009" ixy="0" ixz="0" iyy="0.009" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="right_tool_joint" type="fixed">
    <origin xyz="0.02 0 -0.28" rpy="0 1.5707963267948966 0"/>
    <parent link="right_forearm"/>
    <child link="right_tool"/>
  </joint>
  <link name="right_tool">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
</robot>
