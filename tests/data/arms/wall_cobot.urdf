<?xml version="1.0"?>
<!-- A wall-mounted collaborative arm with three parallel axes (2, 3, 4; the elbow's reversed), shaped like the UR10e's dimensions but not its layout: a base rotated a quarter turn, wrist offsets on both sides, a tilted tool, and joints that span two turns. A test model of tripgen. -->
<robot name="wall_cobot">
  <link name="base_link"/>
  <link name="mount">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="base_link"/>
    <child link="mount"/>
    <origin xyz="0 0 1.2" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="shoulder_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="mount"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.181" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="3"/>
  </joint>
  <link name="upper_arm_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.176 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="3"/>
  </joint>
  <link name="forearm_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.613 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.879793" upper="2.879793" effort="100" velocity="3"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="wrist_1" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0.571 -0.137 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="3"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.135 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="3"/>
  </joint>
  <link name="wrist_3_link">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.116" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="3"/>
  </joint>
  <link name="tcp">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="tcp" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tcp"/>
    <origin xyz="0 0.09 0.03" rpy="-1.5707963267948966 0 0.3"/>
  </joint>
</robot>
