<mujoco model="arm">
  <include file="common/materials.xml"/>
  <worldbody>
    <body name="arm" pos="0 0 0.5">
      <joint name="shoulder" axis="0 1 0"/>
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
