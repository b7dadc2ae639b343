<mujoco model="nested_free">
  <worldbody>
    <body name="base">
      <joint name="swing" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.05"/>
      <body name="bob" pos="0 0 -0.5">
        <freejoint name="loose"/>
        <geom type="sphere" size="0.1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
