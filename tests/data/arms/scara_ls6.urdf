<?xml version="1.0"?>
<!-- A four-axis SCARA shaped like an Epson LS6 (arm 1 325 mm, arm 2 275 mm, a 200 mm quill that moves down, a tool roll about it; a tool offset from the quill's axis, as a gripper's fingertips are). Joint limits from its datasheet (J1 +-132 deg, J2 +-150 deg, J3 0..200 mm, J4 +-360 deg); a test model of tripgen, not the vendor's file. -->
<robot name="scara_ls6">
  <link name="base"/>
  <link name="arm1"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm1"/>
    <origin xyz="0 0 0.3845" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.303835" upper="2.303835" effort="100" velocity="7"/>
  </joint>
  <link name="arm2"/>
  <joint name="j2" type="revolute">
    <parent link="arm1"/>
    <child link="arm2"/>
    <origin xyz="0.325 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.617994" upper="2.617994" effort="100" velocity="11"/>
  </joint>
  <link name="quill"/>
  <joint name="j3" type="prismatic">
    <parent link="arm2"/>
    <child link="quill"/>
    <origin xyz="0.275 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.2" effort="100" velocity="1.1"/>
  </joint>
  <link name="flange"/>
  <joint name="j4" type="revolute">
    <parent link="quill"/>
    <child link="flange"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="100" velocity="40"/>
  </joint>
  <!-- the fingertips: a fixed joint sharing its name with its child link -->
  <link name="tcp"/>
  <joint name="tcp" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0.03 0 -0.08" rpy="3.141592653589793 0 0"/>
  </joint>
</robot>
