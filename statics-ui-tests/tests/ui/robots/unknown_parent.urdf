<?xml version="1.0"?>
<robot name="arm">
  <link name="base_link"/>
  <link name="upper">
    <inertial>
      <mass value="2.0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_lnk"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
