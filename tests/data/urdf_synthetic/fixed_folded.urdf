<?xml version="1.0"?>
<!-- Synthetic 2-DOF arm for symdyn's fixed-joint lumping test (written for the tests). the tool of fixed_tip.urdf folded into link2 by hand:
     link2 (m 2, c (0.5,0,0), I diag(0.01,0.1,0.1)) + tool (m 1, c = (1,0,0) + Rz(pi/2) (0.1,0,0) = (1,0.1,0),
     I = Rz diag(0.002,0.004,0.003) Rz^T = diag(0.004,0.002,0.003)): m = 3, c = (2/3, 1/30, 0),
     I = sum of I_k + m_k S(c_k - c) with S(r) = (r.r) E - r r^T:
     ixx = 31/1500, ixy = -1/30, iyy = 403/1500, izz = 829/3000 -->
<robot name="fixed_folded">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1" lower="-3" upper="3"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.4" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1" lower="-3" upper="3"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.66666666666666663 0.033333333333333333 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.020666666666666667" ixy="-0.033333333333333333" ixz="0" iyy="0.26866666666666666" iyz="0" izz="0.27633333333333333"/>
    </inertial>
  </link>
</robot>
