<mujoco model="arm">
  <default>
    <default class="link">
      <geom type="capsule" size="0.02"/>
    </default>
  </default>
  <worldbody>
    <body name="arm" pos="0 0 0.5" childclass="lnk">
      <joint name="shoulder" axis="0 1 0"/>
      <geom fromto="0 0 0 0.3 0 0"/>
    </body>
  </worldbody>
</mujoco>
