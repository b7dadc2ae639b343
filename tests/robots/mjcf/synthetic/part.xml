<!-- Included by oddities.xml (inside <worldbody>). -->
<mujoco>
  <body name="leg" pos="-0.2 0.1 0.4" euler="0 90 0">
    <joint name="j_leg" type="hinge" axis="1 0 0" pos="0 0 0.02"/>
    <geom type="capsule" size="0.02 0.1" density="1200"/>
    <geom type="sphere" size="0.03" pos="0 0 0.1"/>
  </body>
</mujoco>
