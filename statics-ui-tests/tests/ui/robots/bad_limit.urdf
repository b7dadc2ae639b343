<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="1"/></inertial></link>
  <joint name="q1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="2.9" upper="-2.9" effort="10" velocity="1"/>
  </joint>
</robot>
