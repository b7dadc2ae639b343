<!-- Written for this crate's tests (not a shipped model): one of each accepted oddity of
     the MJCF reader, checked against MuJoCo by mujoco_oracle.py. -->
<mujoco model="oddities">
  <compiler angle="degree" eulerseq="zYx" inertiagrouprange="0 2"/>
  <option gravity="0.3 -0.2 -9.81"/>
  <default>
    <joint axis="0 1 0"/>
    <geom type="capsule" density="800"/>
    <default class="arm">
      <joint type="hinge" range="-120 120"/>
      <geom size="0.03"/>
      <default class="slider">
        <joint type="slide" axis="1 0 1" range="-0.2 0.3"/>
      </default>
    </default>
    <site quat="0.9 0.1 0.3 -0.2"/>
  </default>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <site name="world_site" pos="0.1 0.2 0.3" euler="10 20 30"/>
    <body name="base" pos="0.1 0 0.5" quat="2 0.2 -0.4 0.6" childclass="arm">
      <joint name="j_base" pos="0.05 0.02 -0.01" axis="0.3 0.4 1" ref="15"/>
      <geom fromto="0 0 0 0.3 0.1 0.05"/>
      <geom type="box" fromto="0 0 0 0 0.2 0.1" size="0.02 0.03"/>
      <geom type="sphere" size="0.05" pos="0.2 0 0" group="3"/>
      <site name="base_tip" pos="0.3 0.1 0.05"/>
      <site name="base_rod" type="capsule" size="0.01" fromto="0.1 0.2 0.3 0.4 -0.1 0.5"/>
      <site name="base_down" type="box" size="0.01 0.01" fromto="0 0 0 0 0 1" quat="0 0 1 0"/>
      <body name="elbow" pos="0.3 0.1 0.05" axisangle="1 1 0 35">
        <joint name="j_elbow_a" pos="0.01 0 0" ref="-20"/>
        <joint name="j_elbow_b" class="slider" pos="0 0.02 0" ref="0.1"/>
        <joint name="j_elbow_c" axis="0 0 1" pos="0.02 0.01 0.03" range="-30 60"/>
        <geom type="ellipsoid" size="0.03 0.04 0.05" pos="0.05 0 0"/>
        <geom type="ellipsoid" fromto="0 0 0 0 0 0.2" size="0.02 0.03"/>
        <geom type="cylinder" size="0.02 0.1" pos="0 0.1 0" mass="0.7"/>
        <site name="elbow_site" pos="0 0 0.2" xyaxes="0 1 0 -1 0.5 0.2"/>
        <body name="weld" pos="0.1 0 0.2" euler="30 -40 50">
          <geom type="box" size="0.02 0.03 0.04"/>
          <body name="hand" pos="0 0 0.1" zaxis="0.2 -0.3 1">
            <inertial pos="0.01 0.02 0.03" mass="0.4" diaginertia="1e-3 1e-3 1e-3"/>
            <joint name="j_hand" type="slide" axis="0 0 1" limited="false" range="-1 1"/>
            <site name="hand_site" pos="0.02 0 0" zaxis="0 0 -1"/>
          </body>
        </body>
      </body>
    </body>
    <include file="part.xml"/>
  </worldbody>
  <equality>
    <connect name="tie" body1="hand" body2="leg" anchor="0.05 0.01 0"/>
    <weld name="glue" body1="elbow" body2="leg" anchor="0.02 0 0.01"/>
    <joint name="gear" joint1="j_leg" joint2="j_base" polycoef="0.1 -0.5 0 0 0"/>
  </equality>
</mujoco>
