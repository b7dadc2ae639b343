<mujoco model="mesh arm">
  <asset>
    <mesh name="link" file="link.stl"/>
  </asset>
  <worldbody>
    <body name="arm" pos="0 0 0.5">
      <joint name="shoulder" axis="0 1 0"/>
      <geom type="mesh" mesh="link"/>
    </body>
  </worldbody>
</mujoco>
