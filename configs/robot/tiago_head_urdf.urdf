<?xml version="1.0"?>
<!--
  TIAGo head chain (pan, tilt, front camera) as published by PAL Robotics in tiago_description
  (pal-robotics/tiago_robot, tiago_description/urdf/head/head.urdf.xacro with the orbbec-astra
  camera of urdf/sensors/orbbec_astra.urdf.xacro and the default camera pose of
  urdf/calibration/calibration_constants.urdf.xacro), expanded from xacro by hand: the values are
  as published; meshes, visuals, collisions, transmissions and Gazebo tags are left out, and the
  camera's 1 g optical frames are omitted.
  Source licence: Apache License 2.0, Copyright (c) 2022 PAL Robotics S.L.
  The root torso_lift_link stands for the robot body; its inertial is not part of the head.
  <dynamics damping="0.5" friction="1.0"> are the simulator's placeholders and are not modelled.
-->
<robot name="tiago_head_urdf">
  <link name="torso_lift_link"/>

  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.182 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3089969389957472" upper="1.3089969389957472" effort="5.197" velocity="3.0"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>

  <link name="head_1_link">
    <inertial>
      <origin xyz="-0.00508 0.00237 0.07229" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.62220"/>
      <inertia ixx="0.00119200000" ixy="-0.00000700000" ixz="0.00009600000"
               iyy="0.00140200000" iyz="0.00000400000" izz="0.00088900000"/>
    </inertial>
  </link>

  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.005 0.0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="0.7853981633974483" effort="2.77" velocity="3.0"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>

  <link name="head_2_link">
    <inertial>
      <origin xyz="0.04700 0.05542 0.00022" rpy="0.00000 0.00000 0.00000"/>
      <mass value="0.66123"/>
      <inertia ixx="0.00462000000" ixy="0.00068900000" ixz="0.00000600000"
               iyy="0.00486100000" iyz="0.00000600000" izz="0.00313200000"/>
    </inertial>
  </link>

  <joint name="head_front_camera_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="head_front_camera_link"/>
    <origin xyz="0.0908 0.08 0.0" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <link name="head_front_camera_link">
    <inertial>
      <origin xyz="-0.00936000000 -0.00003000000 -0.00273000000" rpy="0 0 0"/>
      <mass value="0.21970000000"/>
      <inertia ixx="0.00000429247" ixy="0.00000000000" ixz="0.00000002565"
               iyy="0.00000008027" iyz="0.00000000000" izz="0.00000427339"/>
    </inertial>
  </link>
</robot>
