<mujoco model="ball arm">
  <worldbody>
    <body name="arm" pos="0 0 0.5">
      <joint name="shoulder" type="ball"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
    </body>
  </worldbody>
</mujoco>
