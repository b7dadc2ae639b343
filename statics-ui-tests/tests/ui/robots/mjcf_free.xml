<mujoco model="drone">
  <worldbody>
    <body name="drone" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.02"/>
    </body>
  </worldbody>
</mujoco>
