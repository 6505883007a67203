<mujoco>
  <default>
    <default class="arm">
      <joint axis="0 0 1" range="-2.9 2.9" damping="1"/>
      <default class="visual"><geom type="capsule" size="0.03 0.05" contype="0" conaffinity="0"/></default>
      <default class="finger"><joint type="slide" range="0 0.04"/></default>
    </default>
  </default>
</mujoco>
