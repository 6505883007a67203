<?xml version="1.0"?>
<!-- A UR-shaped arm as cells publish it: a flange, tool0, a wrist camera and a gripper's TCP all
     fixed to the last wrist link (joint and link names shared: tool0, camera, tcp), a finger on
     a prismatic joint, an IMU fixed to the base, a negative wrist axis. -->
<robot name="cell_arm">
  <link name="base_link"/><link name="shoulder_link"/><link name="upper_arm_link"/>
  <link name="forearm_link"/><link name="wrist_1_link"/><link name="wrist_2_link"/>
  <link name="wrist_3_link"/><link name="flange"/><link name="tool0"/><link name="camera"/>
  <link name="gripper_base"/><link name="tcp"/><link name="finger"/><link name="finger_tip"/>
  <link name="base_imu"/>
  <joint name="shoulder_pan" type="revolute"><parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.163" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
  <joint name="shoulder_lift" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.138 0" rpy="0 1.5708 0"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.131 0.425" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="wrist_1" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.392" rpy="0 1.5708 0"/><axis xyz="0 1 0"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
  <joint name="wrist_2" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.127 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
  <joint name="wrist_3" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-6.28" upper="6.28" effort="1" velocity="1"/></joint>
  <joint name="flange_fixed" type="fixed"><parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0.1 0" rpy="0 0 1.5708"/></joint>
  <joint name="tool0" type="fixed"><parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5708 0 1.5708"/></joint>
  <joint name="camera" type="fixed"><parent link="wrist_3_link"/><child link="camera"/>
    <origin xyz="0.05 0.03 -0.04" rpy="0.2 -0.4 0.9"/></joint>
  <joint name="gripper_mount" type="fixed"><parent link="flange"/><child link="gripper_base"/>
    <origin xyz="0 0 0.02" rpy="0 0 0.7854"/></joint>
  <joint name="tcp" type="fixed"><parent link="gripper_base"/><child link="tcp"/>
    <origin xyz="0.01 0 0.145" rpy="0 0 0"/></joint>
  <joint name="finger_joint" type="prismatic"><parent link="gripper_base"/><child link="finger"/>
    <origin xyz="0 0.02 0.08" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="finger_tip_fixed" type="fixed"><parent link="finger"/><child link="finger_tip"/>
    <origin xyz="0 0.005 0.05" rpy="0 0 0"/></joint>
  <joint name="imu_mount" type="fixed"><parent link="base_link"/><child link="base_imu"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 3.1416"/></joint>
</robot>
