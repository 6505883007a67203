<?xml version="1.0"?>
<!--
  panda.urdf - a 7-DOF arm like the Franka Emika Panda, written for tripgen.

  Modelled on the published modified (Craig) Denavit-Hartenberg parameters:
      i   a_{i-1} [m]  d_i [m]   alpha_{i-1} [rad]
      1   0            0.333     0
      2   0            0         -pi/2
      3   0            0.316     pi/2
      4   0.0825       0         pi/2
      5   -0.0825      0.384     -pi/2
      6   0            0         pi/2
      7   0.088        0         pi/2
      F   0            0.107     0          (flange, fixed)
  with theta_i = q_i (no joint offsets) and link frame
      T_i = T_{i-1} * Rx(alpha_{i-1}) * Tx(a_{i-1}) * Rz(theta_i) * Tz(d_i).

  Construction: Rz(theta_i) commutes with Tz(d_i), and Rx(alpha) commutes with
  Tx(a), so the origin of joint i is
      Tx(a_{i-1}) * Rx(alpha_{i-1}) * Tz(d_i)
      = Trans(a_{i-1}, -d_i*sin(alpha_{i-1}), d_i*cos(alpha_{i-1})) * Rx(alpha_{i-1}),
  i.e. xyz = "a  -d*sin(alpha)  d*cos(alpha)", rpy = "alpha 0 0", followed by
  the joint rotation Rz(q_i) (every axis is +z).  The child link of joint i is
  exactly the modified-DH frame {i}.  (cos(+/-pi/2) terms are written as 0.)

  panda_link8 is the flange (fixed joint panda_joint8, Tz(0.107)).
  panda_hand_tcp is a fixed frame 0.1034 m further along z of the flange,
  rotated by -pi/4 about z (written as -0.7853981633974483, i.e. -pi/4 to
  double precision).

  Joint limits are the published Panda position limits; effort (87 / 12 N*m)
  and velocity (2.175 / 2.61 rad/s) are the published values too and are
  ignored by tripgen's kinematics.  No inertial/visual data is given.
-->
<robot name="panda">

  <link name="panda_link0"/>
  <link name="panda_link1"/>
  <link name="panda_link2"/>
  <link name="panda_link3"/>
  <link name="panda_link4"/>
  <link name="panda_link5"/>
  <link name="panda_link6"/>
  <link name="panda_link7"/>
  <link name="panda_link8"/>
  <link name="panda_hand_tcp"/>

  <!-- alpha0 = 0, a0 = 0, d1 = 0.333 -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- alpha1 = -pi/2, a1 = 0, d2 = 0 -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- alpha2 = pi/2, a2 = 0, d3 = 0.316 -> xyz = (0, -0.316, 0) -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- alpha3 = pi/2, a3 = 0.0825, d4 = 0 -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87.0" velocity="2.175"/>
  </joint>

  <!-- alpha4 = -pi/2, a4 = -0.0825, d5 = 0.384 -> xyz = (-0.0825, 0.384, 0) -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- alpha5 = pi/2, a5 = 0, d6 = 0 -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- alpha6 = pi/2, a6 = 0.088, d7 = 0 -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12.0" velocity="2.61"/>
  </joint>

  <!-- flange: alpha = 0, a = 0, d = 0.107 -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>

  <!-- tool centre point: 0.1034 m along flange z, rotated -pi/4 about z -->
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 -0.7853981633974483"/>
  </joint>

</robot>
