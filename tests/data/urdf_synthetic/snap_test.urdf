<?xml version="1.0"?>
<!-- Synthetic chain for symdyn's snapping test (written for the tests): a round-off residual in rpy
     (1e-17, snapped), a truncated pi/2 (1.5708, kept), a non-unit axis along z (normalized to exactly 1),
     an axis along -y, and parts urdfdom alone refuses but that do not enter the dynamics (tolerated):
     a revolute joint without <limit>, a <limit> without velocity, a visual with an undefined material. -->
<robot name="snap_test">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.2" rpy="1e-17 0 0"/>
    <axis xyz="0 0 2"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.3 0 0" rpy="1.5708 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit effort="5"/>
  </joint>
  <link name="l2">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="nowhere"/>
    </visual>
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>
</robot>
