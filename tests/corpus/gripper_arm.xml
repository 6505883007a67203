<mujoco model="gripper_arm">
  <!-- MuJoCo Menagerie style: defaults per class, childclass on the root body, an include -->
  <compiler angle="radian" autolimits="true"/>
  <include file="gripper_arm_defaults.xml"/>
  <worldbody>
    <light pos="0 0 2"/>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="link0" childclass="arm" pos="0 0 0.05">
      <geom class="visual"/>
      <body name="link1" pos="0 0 0.333">
        <geom class="visual"/><joint name="joint1" axis="0 0 1"/>
        <body name="link2" quat="1 -1 0 0">
          <geom class="visual"/><joint name="joint2" range="-1.76 1.76"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <geom class="visual"/><joint name="joint3"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <geom class="visual"/><joint name="joint4" range="-3.07 -0.07"/>
              <body name="hand" pos="0 0 0.107" quat="0.924 0 0 -0.383" childclass="finger">
                <geom class="visual"/>
                <site name="tcp" pos="0 0 0.1034" group="1"/>
                <body name="left_finger" pos="0 0 0.0584">
                  <geom class="visual"/><joint name="finger_joint1" axis="0 1 0"/>
                </body>
                <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                  <geom class="visual"/><joint name="finger_joint2" axis="0 1 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator><position name="act1" joint="joint1"/></actuator>
</mujoco>
