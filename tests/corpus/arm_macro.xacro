<?xml version="1.0"?>
<!-- a macro file, included by dual_arm.urdf.xacro, as ROS description packages split them -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="upper_length" value="0.32"/>
  <xacro:macro name="arm" params="prefix parent *origin reflect">
    <joint name="${prefix}mount" type="fixed">
      <parent link="${parent}"/><child link="${prefix}base"/>
      <xacro:insert_block name="origin"/>
    </joint>
    <link name="${prefix}base"/>
    <xacro:property name="links" value="${['shoulder', 'upper_arm', 'forearm', 'wrist']}"/>
    <joint name="${prefix}shoulder" type="revolute">
      <parent link="${prefix}base"/><child link="${prefix}shoulder"/>
      <origin xyz="0 0 0.1"/><axis xyz="0 0 ${reflect}"/>
      <limit lower="${-pi}" upper="${pi}" effort="5" velocity="2"/>
    </joint>
    <link name="${prefix}shoulder"/>
    <joint name="${prefix}upper_arm" type="revolute">
      <parent link="${prefix}shoulder"/><child link="${prefix}upper_arm"/>
      <origin xyz="0 0.05 0" rpy="${pi/2} 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-2" upper="2" effort="5" velocity="2"/>
    </joint>
    <link name="${prefix}upper_arm"/>
    <joint name="${prefix}forearm" type="revolute">
      <parent link="${prefix}upper_arm"/><child link="${prefix}forearm"/>
      <origin xyz="${upper_length} 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-2.5" upper="2.5" effort="5" velocity="2"/>
    </joint>
    <link name="${prefix}forearm"/>
    <joint name="${prefix}wrist" type="continuous">
      <parent link="${prefix}forearm"/><child link="${prefix}wrist"/>
      <origin xyz="0.28 0 0" rpy="0 ${pi/2} 0"/><axis xyz="0 0 1"/>
    </joint>
    <link name="${prefix}wrist"/>
    <joint name="${prefix}tool" type="fixed">
      <parent link="${prefix}wrist"/><child link="${prefix}tool"/>
      <origin xyz="0 0 0.09"/>
    </joint>
    <link name="${prefix}tool"/>
  </xacro:macro>
</robot>
