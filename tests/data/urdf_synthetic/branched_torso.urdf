<?xml version="1.0"?>
<!-- Synthetic branched robot for symdyn's tree tests (written for the tests, no upstream source).
     A base, a torso turning about z, two 2-DOF arms (the right one with a prismatic forearm and a
     fixed tool with mass) and a fixed sensor with mass on the torso. General axes, inertial
     rotations and products of inertia exercise every part of the URDF conversion. -->
<robot name="branched torso">
  <link name="base">
    <inertial>
      <mass value="20"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <joint name="torso_joint" type="revolute">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="100" velocity="2" lower="-3" upper="3"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0.01 -0.02 0.2" rpy="0.3 -0.2 0.1"/>
      <mass value="4"/>
      <inertia ixx="0.12" ixy="0.004" ixz="-0.003" iyy="0.1" iyz="0.002" izz="0.06"/>
    </inertial>
  </link>
  <joint name="sensor_joint" type="fixed">
    <parent link="torso"/>
    <child link="sensor"/>
    <origin xyz="0.1 0 0.4" rpy="0 0.5 0"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0.02 0 0.01" rpy="0.1 0.2 0.3"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="left_upper"/>
    <origin xyz="0 0.3 0.35" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="50" velocity="2" lower="-2" upper="2"/>
  </joint>
  <link name="left_upper">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="left_elbow" type="continuous">
    <parent link="left_upper"/>
    <child link="left_fore"/>
    <origin xyz="0 0 0.3" rpy="0.2 0 0"/>
    <axis xyz="0 0.6 0.8"/>
  </joint>
  <link name="left_fore">
    <inertial>
      <origin xyz="0.01 0 0.12" rpy="0 0.4 0"/>
      <mass value="1"/>
      <inertia ixx="0.008" ixy="0.0005" ixz="0" iyy="0.007" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="right_upper"/>
    <origin xyz="0 -0.3 0.35" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit effort="50" velocity="2" lower="-2" upper="2"/>
  </joint>
  <link name="right_upper">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="right_slide" type="prismatic">
    <parent link="right_upper"/>
    <child link="right_fore"/>
    <origin xyz="0 0 0.3" rpy="0 0 0.4"/>
    <axis xyz="1 0 0"/>
    <limit effort="50" velocity="1" lower="-0.2" upper="0.2"/>
  </joint>
  <link name="right_fore">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="right_tool_joint" type="fixed">
    <parent link="right_fore"/>
    <child link="right_tool"/>
    <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="right_tool">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
</robot>
