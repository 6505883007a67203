<?xml version="1.0"?>
<robot name="hand">
  <link name="palm"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="thumb_base"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="thumb_tip"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="index_proximal"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="index_middle"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="index_distal"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="index_proximal_origin"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="thumb_roll" type="continuous">
    <parent link="palm"/><child link="thumb_base"/>
    <origin xyz="0.02 0.03 0.01" rpy="0 0 0"/><axis xyz="0.57735 0.57735 -0.57735"/>
  </joint>
  <joint name="thumb_flex" type="revolute">
    <parent link="thumb_base"/><child link="thumb_tip"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="1.4" effort="10" velocity="3"/>
  </joint>
  <joint name="index_proximal" type="revolute">
    <parent link="palm"/><child link="index_proximal"/>
    <origin xyz="0.09 0.01 0" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="1.6" effort="10" velocity="3"/>
  </joint>
  <joint name="index_middle" type="revolute">
    <parent link="index_proximal"/><child link="index_middle"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="1.7" effort="10" velocity="3"/><mimic joint="index_proximal" multiplier="1.1" offset="0.05"/>
  </joint>
  <joint name="index_distal" type="revolute">
    <parent link="index_middle"/><child link="index_distal"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="1.7" effort="10" velocity="3"/><mimic joint="index_middle" multiplier="0.7"/>
  </joint>
  <joint name="index_marker" type="fixed">
    <parent link="index_proximal"/><child link="index_proximal_origin"/>
    <origin xyz="0.01 0 0.005" rpy="0 0 0"/>
  </joint>
</robot>
