<!-- Written for this crate's tests (not a shipped model): radians, an extrinsic Euler
     sequence, settotalmass, boundmass, inertiafromgeom="false" and autolimits="false". -->
<mujoco model="radians">
  <compiler angle="radian" eulerseq="XYZ" inertiafromgeom="false" autolimits="false"
            settotalmass="3.5" boundmass="0.05" boundinertia="1e-4"/>
  <worldbody>
    <body name="a" pos="0 0 1" euler="0.3 -0.5 1.1">
      <joint name="ja" type="hinge" axis="1 0 0" limited="true" range="-1.5 2" ref="0.4"/>
      <inertial pos="0.1 0.2 -0.1" mass="1.2" diaginertia="1e-2 1e-2 1e-2"/>
      <geom type="box" size="1 1 1"/>
      <body name="b" pos="0.5 0 0" axisangle="0 0 1 0.7">
        <joint name="jb" type="hinge" axis="0 1 0" limited="false" range="-3 3"/>
        <inertial pos="0.2 0 0" mass="0.01" diaginertia="1e-4 1e-4 1e-4"/>
        <site name="b_tip" pos="0.4 0 0" quat="0.5 0.5 -0.5 0.5"/>
        <body name="c" pos="0.4 0 0">
          <joint name="jc" type="slide" axis="0 0 1" ref="-0.2"/>
          <geom type="sphere" size="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
