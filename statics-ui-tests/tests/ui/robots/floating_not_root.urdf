<?xml version="1.0"?>
<robot name="arm_with_free_tool">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="1.0"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <mass value="0.3"/>
    </inertial>
  </link>
  <joint name="q1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="free" type="floating">
    <parent link="arm"/>
    <child link="tool"/>
  </joint>
</robot>
