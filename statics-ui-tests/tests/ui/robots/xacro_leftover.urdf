<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="0.3"/>
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="${length} 0 0"/><mass value="1"/></inertial></link>
  <joint name="q1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
</robot>
