<!-- Written for constrained-statics (MIT OR Apache-2.0): a free torso with two hinged legs and
     a slide, to check MJCF free joints (the floating base) against finite differences and
     MuJoCo. -->
<mujoco model="floating_legs">
  <compiler angle="radian"/>
  <option gravity="0.3 -0.2 -9.7"/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="torso" pos="0.1 -0.2 0.8" quat="0.9 0.1 0.3 -0.2">
      <freejoint name="root"/>
      <geom type="box" size="0.2 0.1 0.05" mass="6"/>
      <site name="head" pos="0.2 0 0.1"/>
      <body name="thigh_l" pos="0 0.12 -0.05" euler="0.1 0 0.2">
        <joint name="hip_l" type="hinge" axis="0 1 0" ref="0.2"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.04"/>
        <body name="shin_l" pos="0 0 -0.35">
          <joint name="knee_l" type="hinge" axis="0 1 0.3"/>
          <geom type="capsule" fromto="0 0 0 0.02 0 -0.3" size="0.03"/>
          <site name="foot_l" pos="0.02 0 -0.3"/>
        </body>
      </body>
      <body name="thigh_r" pos="0 -0.12 -0.05">
        <joint name="hip_r" type="hinge" axis="1 0 0" pos="0 0 0.02"/>
        <joint name="slide_r" type="slide" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.04"/>
        <site name="foot_r" pos="0 0 -0.35"/>
      </body>
    </body>
  </worldbody>
</mujoco>
