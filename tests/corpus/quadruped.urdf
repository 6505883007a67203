<?xml version="1.0"?>
<robot name="quadruped">
  <link name="trunk"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="imu"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="camera_optical"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="imu_joint" type="fixed">
    <parent link="trunk"/><child link="imu"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="trunk"/><child link="camera_optical"/>
    <origin xyz="0.3 0 0.05" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="FL_hip"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FL_thigh"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FL_calf"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FL_foot"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FL_hip" type="revolute">
    <parent link="trunk"/><child link="FL_hip"/>
    <origin xyz="0.19 0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="10" velocity="3"/>
  </joint>
  <joint name="FL_thigh" type="revolute">
    <parent link="FL_hip"/><child link="FL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="3.5" effort="10" velocity="3"/>
  </joint>
  <joint name="FL_calf" type="revolute">
    <parent link="FL_thigh"/><child link="FL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.7" upper="-0.9" effort="10" velocity="3"/>
  </joint>
  <joint name="FL_foot" type="fixed">
    <parent link="FL_calf"/><child link="FL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FR_hip"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FR_thigh"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FR_calf"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="FR_foot"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="FR_hip" type="revolute">
    <parent link="trunk"/><child link="FR_hip"/>
    <origin xyz="0.19 -0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="10" velocity="3"/>
  </joint>
  <joint name="FR_thigh" type="revolute">
    <parent link="FR_hip"/><child link="FR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="3.5" effort="10" velocity="3"/>
  </joint>
  <joint name="FR_calf" type="revolute">
    <parent link="FR_thigh"/><child link="FR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.7" upper="-0.9" effort="10" velocity="3"/>
  </joint>
  <joint name="FR_foot" type="fixed">
    <parent link="FR_calf"/><child link="FR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RL_hip"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RL_thigh"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RL_calf"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RL_foot"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="RL_hip" type="revolute">
    <parent link="trunk"/><child link="RL_hip"/>
    <origin xyz="-0.19 0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="10" velocity="3"/>
  </joint>
  <joint name="RL_thigh" type="revolute">
    <parent link="RL_hip"/><child link="RL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="3.5" effort="10" velocity="3"/>
  </joint>
  <joint name="RL_calf" type="revolute">
    <parent link="RL_thigh"/><child link="RL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.7" upper="-0.9" effort="10" velocity="3"/>
  </joint>
  <joint name="RL_foot" type="fixed">
    <parent link="RL_calf"/><child link="RL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RR_hip"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RR_thigh"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RR_calf"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="RR_foot"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="RR_hip" type="revolute">
    <parent link="trunk"/><child link="RR_hip"/>
    <origin xyz="-0.19 -0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="10" velocity="3"/>
  </joint>
  <joint name="RR_thigh" type="revolute">
    <parent link="RR_hip"/><child link="RR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="3.5" effort="10" velocity="3"/>
  </joint>
  <joint name="RR_calf" type="revolute">
    <parent link="RR_thigh"/><child link="RR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.7" upper="-0.9" effort="10" velocity="3"/>
  </joint>
  <joint name="RR_foot" type="fixed">
    <parent link="RR_calf"/><child link="RR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
</robot>
