<?xml version="1.0"?>
<robot name="deep">
  <link name="base"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="seg0"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg0_joint" type="fixed">
    <parent link="base"/><child link="seg0"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.00"/>
  </joint>
  <link name="seg1"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg1_joint" type="fixed">
    <parent link="seg0"/><child link="seg1"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.01"/>
  </joint>
  <link name="seg2"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg2_joint" type="fixed">
    <parent link="seg1"/><child link="seg2"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.02"/>
  </joint>
  <link name="seg3"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg3_joint" type="fixed">
    <parent link="seg2"/><child link="seg3"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.03"/>
  </joint>
  <link name="seg4"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg4_joint" type="fixed">
    <parent link="seg3"/><child link="seg4"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.04"/>
  </joint>
  <link name="seg5"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg5_joint" type="fixed">
    <parent link="seg4"/><child link="seg5"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.05"/>
  </joint>
  <link name="seg6"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg6_joint" type="fixed">
    <parent link="seg5"/><child link="seg6"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.06"/>
  </joint>
  <link name="seg7"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg7_joint" type="fixed">
    <parent link="seg6"/><child link="seg7"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.07"/>
  </joint>
  <link name="seg8"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg8_joint" type="fixed">
    <parent link="seg7"/><child link="seg8"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.08"/>
  </joint>
  <link name="seg9"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg9_joint" type="fixed">
    <parent link="seg8"/><child link="seg9"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.09"/>
  </joint>
  <link name="seg10"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg10_joint" type="fixed">
    <parent link="seg9"/><child link="seg10"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.10"/>
  </joint>
  <link name="seg11"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg11_joint" type="fixed">
    <parent link="seg10"/><child link="seg11"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.11"/>
  </joint>
  <link name="seg12"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg12_joint" type="fixed">
    <parent link="seg11"/><child link="seg12"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.12"/>
  </joint>
  <link name="seg13"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg13_joint" type="fixed">
    <parent link="seg12"/><child link="seg13"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.13"/>
  </joint>
  <link name="seg14"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg14_joint" type="fixed">
    <parent link="seg13"/><child link="seg14"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.14"/>
  </joint>
  <link name="seg15"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg15_joint" type="fixed">
    <parent link="seg14"/><child link="seg15"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.15"/>
  </joint>
  <link name="seg16"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg16_joint" type="fixed">
    <parent link="seg15"/><child link="seg16"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.16"/>
  </joint>
  <link name="seg17"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg17_joint" type="fixed">
    <parent link="seg16"/><child link="seg17"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.17"/>
  </joint>
  <link name="seg18"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg18_joint" type="fixed">
    <parent link="seg17"/><child link="seg18"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.18"/>
  </joint>
  <link name="seg19"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg19_joint" type="fixed">
    <parent link="seg18"/><child link="seg19"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.19"/>
  </joint>
  <link name="seg20"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg20_joint" type="fixed">
    <parent link="seg19"/><child link="seg20"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.20"/>
  </joint>
  <link name="seg21"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg21_joint" type="fixed">
    <parent link="seg20"/><child link="seg21"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.21"/>
  </joint>
  <link name="seg22"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg22_joint" type="fixed">
    <parent link="seg21"/><child link="seg22"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.22"/>
  </joint>
  <link name="seg23"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg23_joint" type="fixed">
    <parent link="seg22"/><child link="seg23"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.23"/>
  </joint>
  <link name="seg24"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg24_joint" type="fixed">
    <parent link="seg23"/><child link="seg24"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.24"/>
  </joint>
  <link name="seg25"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg25_joint" type="fixed">
    <parent link="seg24"/><child link="seg25"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.25"/>
  </joint>
  <link name="seg26"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg26_joint" type="fixed">
    <parent link="seg25"/><child link="seg26"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.26"/>
  </joint>
  <link name="seg27"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg27_joint" type="fixed">
    <parent link="seg26"/><child link="seg27"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.27"/>
  </joint>
  <link name="seg28"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg28_joint" type="fixed">
    <parent link="seg27"/><child link="seg28"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.28"/>
  </joint>
  <link name="seg29"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg29_joint" type="fixed">
    <parent link="seg28"/><child link="seg29"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.29"/>
  </joint>
  <link name="seg30"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg30_joint" type="fixed">
    <parent link="seg29"/><child link="seg30"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.30"/>
  </joint>
  <link name="seg31"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg31_joint" type="fixed">
    <parent link="seg30"/><child link="seg31"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.31"/>
  </joint>
  <link name="seg32"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg32_joint" type="fixed">
    <parent link="seg31"/><child link="seg32"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.32"/>
  </joint>
  <link name="seg33"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg33_joint" type="fixed">
    <parent link="seg32"/><child link="seg33"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.33"/>
  </joint>
  <link name="seg34"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg34_joint" type="fixed">
    <parent link="seg33"/><child link="seg34"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.34"/>
  </joint>
  <link name="seg35"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg35_joint" type="fixed">
    <parent link="seg34"/><child link="seg35"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.35"/>
  </joint>
  <link name="seg36"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg36_joint" type="fixed">
    <parent link="seg35"/><child link="seg36"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.36"/>
  </joint>
  <link name="seg37"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg37_joint" type="fixed">
    <parent link="seg36"/><child link="seg37"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.37"/>
  </joint>
  <link name="seg38"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg38_joint" type="fixed">
    <parent link="seg37"/><child link="seg38"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.38"/>
  </joint>
  <link name="seg39"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg39_joint" type="fixed">
    <parent link="seg38"/><child link="seg39"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.39"/>
  </joint>
  <link name="seg40"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg40_joint" type="fixed">
    <parent link="seg39"/><child link="seg40"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.40"/>
  </joint>
  <link name="seg41"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg41_joint" type="fixed">
    <parent link="seg40"/><child link="seg41"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.41"/>
  </joint>
  <link name="seg42"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg42_joint" type="fixed">
    <parent link="seg41"/><child link="seg42"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.42"/>
  </joint>
  <link name="seg43"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg43_joint" type="fixed">
    <parent link="seg42"/><child link="seg43"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.43"/>
  </joint>
  <link name="seg44"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg44_joint" type="fixed">
    <parent link="seg43"/><child link="seg44"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.44"/>
  </joint>
  <link name="seg45"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg45_joint" type="fixed">
    <parent link="seg44"/><child link="seg45"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.45"/>
  </joint>
  <link name="seg46"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg46_joint" type="fixed">
    <parent link="seg45"/><child link="seg46"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.46"/>
  </joint>
  <link name="seg47"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg47_joint" type="fixed">
    <parent link="seg46"/><child link="seg47"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.47"/>
  </joint>
  <link name="seg48"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg48_joint" type="fixed">
    <parent link="seg47"/><child link="seg48"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.48"/>
  </joint>
  <link name="seg49"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg49_joint" type="fixed">
    <parent link="seg48"/><child link="seg49"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.49"/>
  </joint>
  <link name="seg50"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg50_joint" type="fixed">
    <parent link="seg49"/><child link="seg50"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.50"/>
  </joint>
  <link name="seg51"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg51_joint" type="fixed">
    <parent link="seg50"/><child link="seg51"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.51"/>
  </joint>
  <link name="seg52"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg52_joint" type="fixed">
    <parent link="seg51"/><child link="seg52"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.52"/>
  </joint>
  <link name="seg53"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg53_joint" type="fixed">
    <parent link="seg52"/><child link="seg53"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.53"/>
  </joint>
  <link name="seg54"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg54_joint" type="fixed">
    <parent link="seg53"/><child link="seg54"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.54"/>
  </joint>
  <link name="seg55"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg55_joint" type="fixed">
    <parent link="seg54"/><child link="seg55"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.55"/>
  </joint>
  <link name="seg56"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg56_joint" type="fixed">
    <parent link="seg55"/><child link="seg56"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.56"/>
  </joint>
  <link name="seg57"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg57_joint" type="fixed">
    <parent link="seg56"/><child link="seg57"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.57"/>
  </joint>
  <link name="seg58"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg58_joint" type="fixed">
    <parent link="seg57"/><child link="seg58"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.58"/>
  </joint>
  <link name="seg59"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="seg59_joint" type="fixed">
    <parent link="seg58"/><child link="seg59"/>
    <origin xyz="0 0 0.01" rpy="0 0 0.59"/>
  </joint>
  <link name="sensor0"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor0_mount" type="fixed">
    <parent link="seg30"/><child link="sensor0"/>
    <origin xyz="0.1000 0.0000 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor1"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor1_mount" type="fixed">
    <parent link="seg30"/><child link="sensor1"/>
    <origin xyz="0.0540 0.0841 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor2"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor2_mount" type="fixed">
    <parent link="seg30"/><child link="sensor2"/>
    <origin xyz="-0.0416 0.0909 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor3"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor3_mount" type="fixed">
    <parent link="seg30"/><child link="sensor3"/>
    <origin xyz="-0.0990 0.0141 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor4"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor4_mount" type="fixed">
    <parent link="seg30"/><child link="sensor4"/>
    <origin xyz="-0.0654 -0.0757 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor5"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor5_mount" type="fixed">
    <parent link="seg30"/><child link="sensor5"/>
    <origin xyz="0.0284 -0.0959 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor6"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor6_mount" type="fixed">
    <parent link="seg30"/><child link="sensor6"/>
    <origin xyz="0.0960 -0.0279 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor7"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor7_mount" type="fixed">
    <parent link="seg30"/><child link="sensor7"/>
    <origin xyz="0.0754 0.0657 0" rpy="0 0 0"/>
  </joint>
  <link name="sensor8"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="sensor8_mount" type="fixed">
    <parent link="seg30"/><child link="sensor8"/>
    <origin xyz="-0.0146 0.0989 0" rpy="0 0 0"/>
  </joint>
  <link name="a0"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a0" type="revolute">
    <parent link="seg59"/><child link="a0"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="0 0 -1"/><limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="a1"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a1" type="revolute">
    <parent link="a0"/><child link="a1"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="a2"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a2" type="prismatic">
    <parent link="a1"/><child link="a2"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-0.1" upper="0.1" effort="10" velocity="3"/>
  </joint>
  <link name="a3"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a3" type="revolute">
    <parent link="a2"/><child link="a3"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="a4"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a4" type="revolute">
    <parent link="a3"/><child link="a4"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="tool"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool" type="fixed">
    <parent link="a4"/><child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
