<?xml version="1.0"?>
<robot name="dual_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="torso_height" default="0.8"/>
  <xacro:include filename="arm_macro.xacro"/>
  <link name="world"/>
  <joint name="torso" type="prismatic">
    <parent link="world"/><child link="torso"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.4" effort="50" velocity="0.1"/>
    <origin xyz="0 0 $(arg torso_height)"/>
  </joint>
  <link name="torso"/>
  <xacro:arm prefix="left_" parent="torso" reflect="1"><origin xyz="0 0.2 0.3" rpy="-0.5 0 0"/></xacro:arm>
  <xacro:arm prefix="right_" parent="torso" reflect="-1"><origin xyz="0 -0.2 0.3" rpy="0.5 0 0"/></xacro:arm>
</robot>
