<?xml version="1.0"?>
<!-- Kinematic and inertial elements of Gepetto/example-robot-data@39aa94379908fa743da90b21dc9e1fb8308f746b:robots/tiago_description/robots/tiago.urdf (BSD-3-Clause); visuals, collisions and simulator tags removed by scripts/strip_urdf.py. -->
<robot name="tiago">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00000106 0.00000109 0.0000387" />
      <mass value="28.26649" />
      <inertia ixx="0.465408937" ixy="0.002160024" ixz="-0.001760255" iyy="0.483193291" iyz="-0.000655952" izz="0.550939703" />
    </inertial>
  </link>
  <link name="base_footprint">
    <inertial>
      <mass value="0.0" />
      <origin xyz="0.0 0.0 0.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.0985" />
    <child link="base_link" />
    <parent link="base_footprint" />
  </joint>
  <link name="base_cover_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.22414000000 0.00002000000 0.04681000000" />
      <mass value="0.25821000000" />
      <inertia ixx="0.00023719188" ixy="0.00000006119" ixz="-0.00000011799" iyy="0.00028335052" iyz="0.00000000774" izz="0.00038497063" />
    </inertial>
  </link>
  <joint name="cover_joint" type="fixed">
    <parent link="base_footprint" />
    <child link="base_cover_link" />
    <origin rpy="0 0 0" xyz="0 0 0.13" />
  </joint>
  <link name="base_antenna_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.000001" />
      <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849" />
    </inertial>
  </link>
  <joint name="base_antenna_left_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_antenna_left_link" />
    <origin rpy="0 0 0" xyz="-0.201 0.1062 0.195" />
  </joint>
  <link name="base_antenna_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.000001" />
      <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849" />
    </inertial>
  </link>
  <joint name="base_antenna_right_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_antenna_right_link" />
    <origin rpy="0 0 0" xyz="-0.201 -0.1062 0.195" />
  </joint>
  <link name="base_imu_link">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001" />
    </inertial>
  </link>
  <joint name="base_imu_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_imu_link" />
    <origin rpy="0 3.14159265359 1.57079632679" xyz="0.10171 0 0.11282" />
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.00207" />
      <mass value="1.82362" />
      <inertia ixx="0.00499743171" ixy="4.464e-08" ixz="-0.00000002245" iyy="0.00499741733" iyz="-1.64e-09" izz="0.00839239692" />
    </inertial>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link" />
    <child link="wheel_right_link" />
    <origin rpy="-1.57079632679 0 0" xyz="0 -0.2022 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="10.152284264" />
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.00207" />
      <mass value="1.82362" />
      <inertia ixx="0.00499743171" ixy="-4.464e-08" ixz="-0.00000002245" iyy="0.00499741733" iyz="1.64e-09" izz="0.00839239692" />
    </inertial>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link" />
    <child link="wheel_left_link" />
    <origin rpy="-1.57079632679 0 0" xyz="0 0.2022 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="10.152284264" />
  </joint>
  <link name="caster_front_right_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01108 0.00003 -0.030" />
      <mass value="0.101" />
      <inertia ixx="0.00002779423" ixy="-0.00000001384" ixz="0.0000074479" iyy="0.00002767062" iyz="-0.00000002774" izz="0.00001727605" />
    </inertial>
  </link>
  <link name="caster_front_right_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.03677" />
      <inertia ixx="0.00000755221" ixy="0" ixz="0" iyy="0.00000755221" iyz="0" izz="0.00001281996" />
    </inertial>
  </link>
  <joint name="caster_front_right_1_joint" type="fixed">
    <parent link="base_link" />
    <child link="caster_front_right_1_link" />
    <origin rpy="0 0 0" xyz="0.1695 -0.102 -0.0335" />
    <axis xyz="0 0 1" />
  </joint>
  <joint name="caster_front_right_2_joint" type="fixed">
    <parent link="caster_front_right_1_link" />
    <child link="caster_front_right_2_link" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_front_left_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01108 0.00003 -0.030" />
      <mass value="0.101" />
      <inertia ixx="0.00002779423" ixy="-0.00000001384" ixz="0.0000074479" iyy="0.00002767062" iyz="-0.00000002774" izz="0.00001727605" />
    </inertial>
  </link>
  <link name="caster_front_left_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.03677" />
      <inertia ixx="0.00000755221" ixy="0" ixz="0" iyy="0.00000755221" iyz="0" izz="0.00001281996" />
    </inertial>
  </link>
  <joint name="caster_front_left_1_joint" type="fixed">
    <parent link="base_link" />
    <child link="caster_front_left_1_link" />
    <origin rpy="0 0 0" xyz="0.1695 0.102 -0.0335" />
    <axis xyz="0 0 1" />
  </joint>
  <joint name="caster_front_left_2_joint" type="fixed">
    <parent link="caster_front_left_1_link" />
    <child link="caster_front_left_2_link" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_back_right_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01108 0.00003 -0.030" />
      <mass value="0.101" />
      <inertia ixx="0.00002779423" ixy="-0.00000001384" ixz="0.0000074479" iyy="0.00002767062" iyz="-0.00000002774" izz="0.00001727605" />
    </inertial>
  </link>
  <link name="caster_back_right_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.03677" />
      <inertia ixx="0.00000755221" ixy="0" ixz="0" iyy="0.00000755221" iyz="0" izz="0.00001281996" />
    </inertial>
  </link>
  <joint name="caster_back_right_1_joint" type="fixed">
    <parent link="base_link" />
    <child link="caster_back_right_1_link" />
    <origin rpy="0 0 0" xyz="-0.1735 -0.102 -0.0335" />
    <axis xyz="0 0 1" />
  </joint>
  <joint name="caster_back_right_2_joint" type="fixed">
    <parent link="caster_back_right_1_link" />
    <child link="caster_back_right_2_link" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_back_left_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01108 0.00003 -0.030" />
      <mass value="0.101" />
      <inertia ixx="0.00002779423" ixy="-0.00000001384" ixz="0.0000074479" iyy="0.00002767062" iyz="-0.00000002774" izz="0.00001727605" />
    </inertial>
  </link>
  <link name="caster_back_left_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.03677" />
      <inertia ixx="0.00000755221" ixy="0" ixz="0" iyy="0.00000755221" iyz="0" izz="0.00001281996" />
    </inertial>
  </link>
  <joint name="caster_back_left_1_joint" type="fixed">
    <parent link="base_link" />
    <child link="caster_back_left_1_link" />
    <origin rpy="0 0 0" xyz="-0.1735 0.102 -0.0335" />
    <axis xyz="0 0 1" />
  </joint>
  <joint name="caster_back_left_2_joint" type="fixed">
    <parent link="caster_back_left_1_link" />
    <child link="caster_back_left_2_link" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="torso_fixed_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.02435 -0.00464 0.15900" />
      <mass value="14.01360" />
      <inertia ixx="0.38341100000" ixy="0.00036400000" ixz="-0.02438900000" iyy="0.40577300000" iyz="-0.00078200000" izz="0.07699800000" />
    </inertial>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.062 0.0 0.193" />
    <parent link="base_link" />
    <child link="torso_fixed_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_fixed_column_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001" />
    </inertial>
  </link>
  <joint name="torso_fixed_column_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.062 0 0.195" />
    <parent link="base_link" />
    <child link="torso_fixed_column_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.04361 -0.00116 -0.17334" />
      <mass value="6.93198" />
      <inertia ixx="0.24487000000" ixy="-0.00145600000" ixz="-0.00974200000" iyy="0.24926900000" iyz="0.00828100000" izz="0.09039500000" />
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.597" />
    <parent link="torso_fixed_link" />
    <child link="torso_lift_link" />
    <axis xyz="0 0 1" />
    <limit effort="2000" lower="0" upper="0.35" velocity="0.07" />
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.00508 0.00237 0.07229" />
      <mass value="0.62220" />
      <inertia ixx="0.00119200000" ixy="-0.00000700000" ixz="0.00009600000" iyy="0.00140200000" iyz="0.00000400000" izz="0.00088900000" />
    </inertial>
  </link>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="head_1_link" />
    <origin rpy="0 0 0" xyz="0.182 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit effort="5.197" lower="-1.308996939" upper="1.308996939" velocity="3.0" />
  </joint>
  <link name="head_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.04700 0.05542 0.00022" />
      <mass value="0.66123" />
      <inertia ixx="0.00462000000" ixy="0.00068900000" ixz="0.00000600000" iyy="0.00486100000" iyz="0.00000600000" izz="0.00313200000" />
    </inertial>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link" />
    <child link="head_2_link" />
    <origin rpy="1.57079632679 0 0" xyz="0.005 0.0 0.098" />
    <axis xyz="0 0 1" />
    <limit effort="2.77" lower="-1.0471975512" upper="0.785398163397" velocity="3.0" />
  </joint>
  <joint name="xtion_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 0.0" xyz="0.0908 0.08 0.0" />
    <parent link="head_2_link" />
    <child link="xtion_link" />
  </joint>
  <link name="xtion_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00936000000 -0.00003000000 -0.00273000000" />
      <mass value="0.21970000000" />
      <inertia ixx="0.00000429247" ixy="0.00000000000" ixz="0.00000002565" iyy="0.00000008027" iyz="0.00000000000" izz="0.00000427339" />
    </inertial>
  </link>
  <joint name="xtion_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_link" />
    <child link="xtion_optical_frame" />
  </joint>
  <link name="xtion_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_depth_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.047 0.0" />
    <parent link="xtion_link" />
    <child link="xtion_depth_frame" />
  </joint>
  <link name="xtion_depth_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_depth_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_depth_frame" />
    <child link="xtion_depth_optical_frame" />
  </joint>
  <link name="xtion_depth_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_rgb_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.022 0.0" />
    <parent link="xtion_link" />
    <child link="xtion_rgb_frame" />
  </joint>
  <link name="xtion_rgb_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_rgb_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_rgb_frame" />
    <child link="xtion_rgb_optical_frame" />
  </joint>
  <link name="xtion_rgb_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <link name="arm_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.063989 0.022546 -0.014608" />
      <mass value="2.083078" />
      <inertia ixx="0.003003" ixy="0.002396" ixz="0.001531" iyy="0.008613" iyz="0.000588" izz="0.009348" />
    </inertial>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="arm_1_link" />
    <origin rpy="0 0 -1.57079632679" xyz="0.15505 0.014 -0.151" />
    <axis xyz="0 0 1" />
    <limit effort="39.0" lower="0.0" upper="2.74889357189" velocity="2.7" />
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.035264 0.000327 0.008489" />
      <mass value="1.792499" />
      <inertia ixx="0.001683" ixy="-0.000010" ixz="-0.000387" iyy="0.004708" iyz="-0.000028" izz="0.004780" />
    </inertial>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link" />
    <child link="arm_2_link" />
    <origin rpy="1.57079632679 0.0 0.0" xyz="0.125 0.0165 -0.031" />
    <axis xyz="0 0 1" />
    <limit effort="39.0" lower="-1.57079632679" upper="1.0908307825" velocity="3.66" />
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.007956 0.005368 -0.136320" />
      <mass value="2.275860" />
      <inertia ixx="0.018178" ixy="-0.000143" ixz="0.001379" iyy="0.018552" iyz="-0.000888" izz="0.002774" />
    </inertial>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link" />
    <child link="arm_3_link" />
    <origin rpy="-1.57079632679 0.0 1.57079632679" xyz="0.0895 0.0 0.0015" />
    <axis xyz="0 0 1" />
    <limit effort="17.86" lower="-3.53429173529" upper="1.57079632679" velocity="4.58" />
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.095658 0.014666 0.018133" />
      <mass value="1.892788" />
      <inertia ixx="0.002542" ixy="-0.000956" ixz="-0.001457" iyy="0.011789" iyz="0.000229" izz="0.012058" />
    </inertial>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link" />
    <child link="arm_4_link" />
    <origin rpy="-1.57079632679 -1.57079632679 0.0" xyz="-0.02 -0.027 -0.222" />
    <axis xyz="0 0 1" />
    <limit effort="17.86" lower="-0.392699081699" upper="2.35619449019" velocity="4.58" />
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00003 -0.00028 0.07831" />
      <mass value="1.07424" />
      <inertia ixx="0.00168000000" ixy="0.00000100000" ixz="-0.00001500000" iyy="0.00160300000" iyz="-0.00001900000" izz="0.00040400000" />
    </inertial>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link" />
    <child link="arm_5_link" />
    <origin rpy="0.0 -1.57079632679 0.0" xyz="-0.162 0.02 0.027" />
    <axis xyz="0 0 1" />
    <limit effort="3" lower="-2.09439510239" upper="2.09439510239" velocity="1.95" />
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00531 0.00021 0.00002" />
      <mass value="0.28722" />
      <inertia ixx="0.00005900000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00010600000" iyz="0.00000000000" izz="0.00012600000" />
    </inertial>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link" />
    <child link="arm_6_link" />
    <origin rpy="0.0 -1.57079632679 -1.57079632679" xyz="0 0 0.15" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-1.41371669412" upper="1.41371669412" velocity="1.76" />
  </joint>
  <link name="arm_7_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00011 -0.00034 0.02405" />
      <mass value="0.05935" />
      <inertia ixx="0.00001400000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00001400000" iyz="0.00000000000" izz="0.00000400000" />
    </inertial>
  </link>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link" />
    <child link="arm_7_link" />
    <origin rpy="1.57079632679 0.0 1.57079632679" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-2.09439510239" upper="2.09439510239" velocity="1.76" />
  </joint>
  <link name="arm_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link" />
    <child link="arm_tool_link" />
    <origin rpy="1.57079632679 -1.57079632679 3.14159265359" xyz="0 0 0.046" />
  </joint>
  <link name="hand_tool_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.00001" ixy="0.0" ixz="0.0" iyy="0.00001" iyz="0.0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="hand_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="wrist_ft_tool_link" />
    <child link="hand_tool_link" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="hand_palm_joint" type="fixed">
    <parent link="wrist_ft_tool_link" />
    <child link="hand_palm_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="hand_palm_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0641 -0.0022 0.0021" />
      <mass value="0.4" />
      <inertia ixx="0.000305100" ixy="0.000005037" ixz="0.000015302" iyy="0.000811920" iyz="0.000007622" izz="0.000655851" />
    </inertial>
  </link>
  <joint name="hand_thumb_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_thumb_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.61799387799" upper="6.28318530718" velocity="3.35" />
  </joint>
  <link name="hand_thumb_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_index_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-3.05432619099" upper="6.80678408278" velocity="3.35" />
  </joint>
  <link name="hand_index_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_mrl_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_mrl_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.53072741539" upper="9.25024503557" velocity="3.56" />
  </joint>
  <link name="hand_mrl_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_thumb_abd_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_thumb_abd_link" />
    <origin rpy="0 -1.1344640138 0" xyz="0.0901 0.0134 0.038" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="1.57079632679" velocity="2.0" />
  </joint>
  <link name="hand_thumb_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0132 0.0037 -0.0017" />
      <mass value="0.014" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_thumb_virtual_1_joint" type="revolute">
    <parent link="hand_thumb_abd_link" />
    <child link="hand_thumb_virtual_1_link" />
    <origin rpy="-1.14423785761 0 0" xyz="0.0225 0.003 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_thumb_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_thumb_flex_1_joint" type="revolute">
    <parent link="hand_thumb_virtual_1_link" />
    <child link="hand_thumb_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_thumb_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_thumb_virtual_2_joint" type="revolute">
    <parent link="hand_thumb_flex_1_link" />
    <child link="hand_thumb_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_thumb_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_thumb_flex_2_joint" type="revolute">
    <parent link="hand_thumb_virtual_2_link" />
    <child link="hand_thumb_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_thumb_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_abd_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_index_abd_link" />
    <origin rpy="-1.57079632679 -0.523598775598 0" xyz="0.1265 0.0042 0.0265" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.523598775598" upper="0.523598775598" velocity="2.0" />
  </joint>
  <link name="hand_index_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_virtual_1_joint" type="revolute">
    <parent link="hand_index_abd_link" />
    <child link="hand_index_virtual_1_link" />
    <origin rpy="1.57079632679 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_flex_1_joint" type="revolute">
    <parent link="hand_index_virtual_1_link" />
    <child link="hand_index_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_virtual_2_joint" type="revolute">
    <parent link="hand_index_flex_1_link" />
    <child link="hand_index_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_flex_2_joint" type="revolute">
    <parent link="hand_index_virtual_2_link" />
    <child link="hand_index_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_virtual_3_joint" type="revolute">
    <parent link="hand_index_flex_2_link" />
    <child link="hand_index_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_index_flex_3_joint" type="revolute">
    <parent link="hand_index_virtual_3_link" />
    <child link="hand_index_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_index_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_abd_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_middle_abd_link" />
    <origin rpy="-1.57079632679 0 0" xyz="0.1335 0.0042 0.007" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.523598775598" upper="0.523598775598" velocity="2.0" />
  </joint>
  <link name="hand_middle_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_virtual_1_joint" type="revolute">
    <parent link="hand_middle_abd_link" />
    <child link="hand_middle_virtual_1_link" />
    <origin rpy="1.57079632679 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_flex_1_joint" type="revolute">
    <parent link="hand_middle_virtual_1_link" />
    <child link="hand_middle_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_virtual_2_joint" type="revolute">
    <parent link="hand_middle_flex_1_link" />
    <child link="hand_middle_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_flex_2_joint" type="revolute">
    <parent link="hand_middle_virtual_2_link" />
    <child link="hand_middle_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_virtual_3_joint" type="revolute">
    <parent link="hand_middle_flex_2_link" />
    <child link="hand_middle_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_middle_flex_3_joint" type="revolute">
    <parent link="hand_middle_virtual_3_link" />
    <child link="hand_middle_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_middle_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_abd_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_ring_abd_link" />
    <origin rpy="-1.57079632679 0.261799387799 0" xyz="0.1265 0.0042 -0.0125" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.523598775598" upper="0.523598775598" velocity="2.0" />
  </joint>
  <link name="hand_ring_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_virtual_1_joint" type="revolute">
    <parent link="hand_ring_abd_link" />
    <child link="hand_ring_virtual_1_link" />
    <origin rpy="1.57079632679 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_flex_1_joint" type="revolute">
    <parent link="hand_ring_virtual_1_link" />
    <child link="hand_ring_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_virtual_2_joint" type="revolute">
    <parent link="hand_ring_flex_1_link" />
    <child link="hand_ring_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_flex_2_joint" type="revolute">
    <parent link="hand_ring_virtual_2_link" />
    <child link="hand_ring_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_virtual_3_joint" type="revolute">
    <parent link="hand_ring_flex_2_link" />
    <child link="hand_ring_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_ring_flex_3_joint" type="revolute">
    <parent link="hand_ring_virtual_3_link" />
    <child link="hand_ring_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_ring_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_abd_joint" type="revolute">
    <parent link="hand_palm_link" />
    <child link="hand_little_abd_link" />
    <origin rpy="-1.57079632679 0.523598775598 0" xyz="0.1165 0.0042 -0.032" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.523598775598" upper="0.523598775598" velocity="2.0" />
  </joint>
  <link name="hand_little_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_virtual_1_joint" type="revolute">
    <parent link="hand_little_abd_link" />
    <child link="hand_little_virtual_1_link" />
    <origin rpy="1.57079632679 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_flex_1_joint" type="revolute">
    <parent link="hand_little_virtual_1_link" />
    <child link="hand_little_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_virtual_2_joint" type="revolute">
    <parent link="hand_little_flex_1_link" />
    <child link="hand_little_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_flex_2_joint" type="revolute">
    <parent link="hand_little_virtual_2_link" />
    <child link="hand_little_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_virtual_3_joint" type="revolute">
    <parent link="hand_little_flex_2_link" />
    <child link="hand_little_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_little_flex_3_joint" type="revolute">
    <parent link="hand_little_virtual_3_link" />
    <child link="hand_little_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.785398163397" velocity="2.0" />
  </joint>
  <link name="hand_little_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <link name="hand_grasping_frame">
    <inertial>
      <mass value="0.0" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0" izz="0.0" />
    </inertial>
  </link>
  <joint name="hand_grasping_fixed_joint" type="fixed">
    <parent link="hand_palm_link" />
    <child link="hand_grasping_frame" />
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.13 0.02 0" />
  </joint>
  <joint name="hand_safety_box_joint" type="fixed">
    <parent link="wrist_ft_tool_link" />
    <child link="hand_safety_box" />
    <origin rpy="0 0 0" xyz="0.1 0.02 0.02" />
  </joint>
  <link name="hand_safety_box">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <link name="wrist_ft_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link" />
    <child link="wrist_ft_link" />
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.00785 0 0" />
  </joint>
  <link name="wrist_ft_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link" />
    <child link="wrist_ft_tool_link" />
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0 0 0.012725" />
  </joint>
  <joint name="rgbd_laser_joint" type="fixed">
    <parent link="base_footprint" />
    <child link="rgbd_laser_link" />
    <origin rpy="0 0 0" xyz="-0.9 0 0" />
  </joint>
  <link name="rgbd_laser_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
</robot>
