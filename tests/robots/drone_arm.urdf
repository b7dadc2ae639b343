<?xml version="1.0"?>
<robot name="drone_arm">
  <link name="world"/>
  <link name="body">
    <inertial>
      <mass value="1.2"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <mass value="0.3"/>
    </inertial>
  </link>
  <joint name="free" type="floating">
    <parent link="world"/>
    <child link="body"/>
  </joint>
  <joint name="q1" type="revolute">
    <parent link="body"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
