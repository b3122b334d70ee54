<?xml version="1.0"?>
<!-- A made-up pan–tilt head for the tests: the base is tilted (a locked torso joint and a
     rotated mount), the pan link has no <inertial>, a chain of fixed links carries the tilt
     joint, the tilt axis is y, and a rotated sensor with its own inertial hangs below it. -->
<robot name="pantilt_y">
  <link name="world"/>
  <joint name="torso_joint" type="revolute">
    <parent link="world"/>
    <child link="torso"/>
    <origin xyz="0 0 0.8" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="50" velocity="1"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.2"/>
      <mass value="5.0"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="mount_joint" type="fixed">
    <parent link="torso"/>
    <child link="mount"/>
    <origin xyz="0.05 0 0.4" rpy="0.15 -0.1 0.3"/>
  </joint>
  <link name="mount"/>
  <joint name="pan_joint" type="revolute">
    <parent link="mount"/>
    <child link="pan_link"/>
    <origin xyz="0.01 0.02 0.05" rpy="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="4.0" velocity="2.5"/>
  </joint>
  <link name="pan_link"/>
  <joint name="bracket_joint" type="fixed">
    <parent link="pan_link"/>
    <child link="bracket"/>
    <origin xyz="0.0 0.0 0.03" rpy="0 0 0.1"/>
  </joint>
  <link name="bracket">
    <inertial>
      <origin xyz="0.01 -0.005 0.02" rpy="0.2 0.1 -0.3"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" iyy="0.0005" izz="0.0003" ixy="0.00001" ixz="-0.00002" iyz="0.000015"/>
    </inertial>
  </link>
  <joint name="riser_joint" type="fixed">
    <parent link="bracket"/>
    <child link="riser"/>
    <origin xyz="0.005 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="riser">
    <inertial>
      <origin xyz="0 0 0.01"/>
      <mass value="0.1"/>
      <inertia ixx="0.00005" iyy="0.00005" izz="0.00002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="tilt_joint" type="revolute">
    <parent link="riser"/>
    <child link="tilt_link"/>
    <origin xyz="0.0 0.0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="0.7" effort="3.0" velocity="2.5"/>
  </joint>
  <link name="tilt_link">
    <inertial>
      <origin xyz="0.03 0.004 0.025" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.003" iyy="0.0035" izz="0.0025" ixy="0.0002" ixz="-0.0001" iyz="0.00005"/>
    </inertial>
  </link>
  <joint name="sensor_joint" type="fixed">
    <parent link="tilt_link"/>
    <child link="sensor"/>
    <origin xyz="0.06 0.0 0.01" rpy="0.4 -0.2 0.7"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="-0.01 0.002 0.0" rpy="0.1 0.3 0.0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" iyy="0.00005" izz="0.0002" ixy="0.0" ixz="0.00001" iyz="0.0"/>
    </inertial>
  </link>
</robot>
