<?xml version="1.0"?>
<!--
  ur5.urdf - a 6-DOF arm like the Universal Robots UR5, written for tripgen.

  Modelled on the published UR5 standard (distal) Denavit-Hartenberg parameters:
      i   d_i [m]    a_i [m]    alpha_i [rad]
      1   0.089159   0          pi/2
      2   0          -0.425     0
      3   0          -0.39225   0
      4   0.10915    0          pi/2
      5   0.09465    0          -pi/2
      6   0.0823     0          0
  with theta_i = q_i (no joint offsets) and
      A_i = Rz(theta_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i).

  Construction: the child link of joint i carries the DH frame {i-1} rotated by
  Rz(q_i) (every joint axis is +z).  The origin of joint i+1 (and of the fixed
  tool0 joint for i = 6) is then Tz(d_i) * Tx(a_i) * Rx(alpha_i), i.e.
  xyz = "a_i 0 d_i", rpy = "alpha_i 0 0".  Hence, for joint values q,
      pose(tool0) = A1(q1) * A2(q2) * ... * A6(q6)
  exactly, up to floating-point rounding.  At q = 0, tool0 sits at
  (a2 + a3, -(d4 + d6), d1 - d5) = (-0.81725, -0.19145, -0.005491).

  Joint limits: +/- 2*pi (6.283185307179586 rad) on all six joints, as on the
  real UR5 (the elbow is NOT restricted to +/- pi here).  Effort limits
  (150 N*m for the three base joints, 28 N*m for the wrist) and velocity
  limits (3.15 rad/s) follow the published UR5 specification; tripgen's
  kinematics ignore them.  No inertial/visual data is given.
-->
<robot name="ur5">

  <link name="base_link"/>
  <link name="shoulder_link"/>
  <link name="upper_arm_link"/>
  <link name="forearm_link"/>
  <link name="wrist_1_link"/>
  <link name="wrist_2_link"/>
  <link name="wrist_3_link"/>
  <link name="tool0"/>

  <!-- joint 1 rotates about z of DH frame {0} = base_link -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
  </joint>

  <!-- Tz(d1) * Rx(alpha1 = pi/2) -->
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
  </joint>

  <!-- Tx(a2 = -0.425) -->
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.15"/>
  </joint>

  <!-- Tx(a3 = -0.39225) -->
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.15"/>
  </joint>

  <!-- Tz(d4) * Rx(alpha4 = pi/2) -->
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.15"/>
  </joint>

  <!-- Tz(d5) * Rx(alpha5 = -pi/2) -->
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.15"/>
  </joint>

  <!-- Tz(d6), alpha6 = 0: tool0 = DH frame {6} (tool flange) -->
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>

</robot>
