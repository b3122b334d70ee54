<?xml version="1.0"?>
<!-- Kinematic and inertial elements of Gepetto/example-robot-data@39aa94379908fa743da90b21dc9e1fb8308f746b:robots/pr2_description/urdf/pr2.urdf (BSD-3-Clause); visuals, collisions and simulator tags removed by scripts/strip_urdf.py. -->
<robot name="pr2">
  <link name="base_link">
    <inertial>
      <mass value="116.0" />
      <origin xyz="-0.061 0.0 0.293" />
      <inertia ixx="5.652232699207" ixy="-0.009719934438" ixz="1.293988226423" iyy="5.669473158652" iyz="-0.007379583694" izz="3.683196351726" />
    </inertial>
  </link>
  <link name="base_footprint">
    <inertial>
      <mass value="1.0" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.01" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.051" />
    <child link="base_link" />
    <parent link="base_footprint" />
  </joint>
  <joint name="base_laser_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0.275 0.0 0.252" />
    <parent link="base_link" />
    <child link="base_laser_link" />
  </joint>
  <link name="base_laser_link" type="laser">
    <inertial>
      <mass value="0.001" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="fl_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0.2246 0.2246 0.0282" />
    <parent link="base_link" />
    <child link="fl_caster_rotation_link" />
  </joint>
  <link name="fl_caster_rotation_link">
    <inertial>
      <mass value="3.473082" />
      <origin xyz="0 0 0.07" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="fl_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="fl_caster_rotation_link" />
    <child link="fl_caster_l_wheel_link" />
  </joint>
  <link name="fl_caster_l_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="fl_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="fl_caster_rotation_link" />
    <child link="fl_caster_r_wheel_link" />
  </joint>
  <link name="fl_caster_r_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="fr_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0.2246 -0.2246 0.0282" />
    <parent link="base_link" />
    <child link="fr_caster_rotation_link" />
  </joint>
  <link name="fr_caster_rotation_link">
    <inertial>
      <mass value="3.473082" />
      <origin xyz="0 0 0.07" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="fr_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="fr_caster_rotation_link" />
    <child link="fr_caster_l_wheel_link" />
  </joint>
  <link name="fr_caster_l_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="fr_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="fr_caster_rotation_link" />
    <child link="fr_caster_r_wheel_link" />
  </joint>
  <link name="fr_caster_r_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="bl_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="-0.2246 0.2246 0.0282" />
    <parent link="base_link" />
    <child link="bl_caster_rotation_link" />
  </joint>
  <link name="bl_caster_rotation_link">
    <inertial>
      <mass value="3.473082" />
      <origin xyz="0 0 0.07" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="bl_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="bl_caster_rotation_link" />
    <child link="bl_caster_l_wheel_link" />
  </joint>
  <link name="bl_caster_l_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="bl_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="bl_caster_rotation_link" />
    <child link="bl_caster_r_wheel_link" />
  </joint>
  <link name="bl_caster_r_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="br_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="-0.2246 -0.2246 0.0282" />
    <parent link="base_link" />
    <child link="br_caster_rotation_link" />
  </joint>
  <link name="br_caster_rotation_link">
    <inertial>
      <mass value="3.473082" />
      <origin xyz="0 0 0.07" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="br_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="br_caster_rotation_link" />
    <child link="br_caster_l_wheel_link" />
  </joint>
  <link name="br_caster_l_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="br_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="br_caster_rotation_link" />
    <child link="br_caster_r_wheel_link" />
  </joint>
  <link name="br_caster_r_wheel_link">
    <inertial>
      <mass value="0.44036" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.012411765597" ixy="-0.000711733678" ixz="0.00050272983" iyy="0.015218160428" iyz="-0.000004273467" izz="0.011763977943" />
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <axis xyz="0 0 1" />
    <limit effort="10000" lower="0.0" upper="0.31" velocity="0.013" />
    <origin rpy="0 0 0" xyz="-0.05 0 0.739675" />
    <parent link="base_link" />
    <child link="torso_lift_link" />
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <mass value="36.248046" />
      <origin xyz="-0.1 0 -0.0885" />
      <inertia ixx="2.771653750257" ixy="0.004284522609" ixz="-0.160418504506" iyy="2.510019507959" iyz="0.029664468704" izz="0.526432355569" />
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 3.14159265359 0" xyz="-0.02977 -0.1497 0.164" />
    <parent link="torso_lift_link" />
    <child link="imu_link" />
  </joint>
  <link name="imu_link">
    <inertial>
      <mass value="0.001" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="2.645" lower="-3.007" upper="3.007" velocity="6" />
    <origin rpy="0.0 0.0 0.0" xyz="-0.01707 0.0 0.38145" />
    <parent link="torso_lift_link" />
    <child link="head_pan_link" />
  </joint>
  <link name="head_pan_link">
    <inertial>
      <mass value="1.611118" />
      <origin rpy="0 0 0" xyz="-0.005717  0.010312 -0.029649" />
      <inertia ixx="0.00482611007" ixy="-0.000144683999" ixz="0.000110076136" iyy="0.005218991412" iyz="-0.000314239509" izz="0.008618784925" />
    </inertial>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="15" lower="-0.471238" upper="1.39626" velocity="5" />
    <origin rpy="0 0 0" xyz="0.068 0 0" />
    <parent link="head_pan_link" />
    <child link="head_tilt_link" />
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <mass value="1.749727" />
      <origin rpy="0 0 0" xyz="0.041935 0.003569 0.028143" />
      <inertia ixx="0.010602303435" ixy="-0.000408814235" ixz="0.00198303894" iyy="0.011874383747" iyz="0.000197908779" izz="0.005516790626" />
    </inertial>
  </link>
  <joint name="head_plate_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0232 0 0.0645" />
    <parent link="head_tilt_link" />
    <child link="head_plate_frame" />
  </joint>
  <link name="head_plate_frame">
    <inertial>
      <mass value="0.01" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="sensor_mount_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <parent link="head_plate_frame" />
    <child link="sensor_mount_link" />
  </joint>
  <link name="sensor_mount_link">
    <inertial>
      <mass value="0.05" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <joint name="high_def_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 -0.109 0.035" />
    <parent link="sensor_mount_link" />
    <child link="high_def_frame" />
  </joint>
  <link name="high_def_frame">
    <inertial>
      <mass value="0.01" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="high_def_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0.0            0.0         0.0" />
    <parent link="high_def_frame" />
    <child link="high_def_optical_frame" />
  </joint>
  <link name="high_def_optical_frame">
    <inertial>
      <mass value="0.01" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="double_stereo_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.003" />
    <parent link="sensor_mount_link" />
    <child link="double_stereo_link" />
  </joint>
  <link name="double_stereo_link">
    <inertial>
      <mass value="0.1" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.01" />
    </inertial>
  </link>
  <joint name="wide_stereo_frame_joint" type="fixed">
    <origin rpy="0.0   0.0   0.0" xyz="0.0 0.03 0.0305" />
    <parent link="double_stereo_link" />
    <child link="wide_stereo_link" />
  </joint>
  <link name="wide_stereo_link">
    <inertial>
      <mass value="0.1" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
  </link>
  <joint name="wide_stereo_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_link" />
    <child link="wide_stereo_optical_frame" />
  </joint>
  <link name="wide_stereo_optical_frame" type="camera" />
  <joint name="wide_stereo_gazebo_l_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="wide_stereo_link" />
    <child link="wide_stereo_gazebo_l_stereo_camera_frame" />
  </joint>
  <link name="wide_stereo_gazebo_l_stereo_camera_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="wide_stereo_gazebo_l_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_gazebo_l_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_l_stereo_camera_optical_frame" />
  </joint>
  <link name="wide_stereo_gazebo_l_stereo_camera_optical_frame" />
  <joint name="wide_stereo_gazebo_r_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.09 0.0" />
    <parent link="wide_stereo_gazebo_l_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_r_stereo_camera_frame" />
  </joint>
  <link name="wide_stereo_gazebo_r_stereo_camera_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="wide_stereo_gazebo_r_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_gazebo_r_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_r_stereo_camera_optical_frame" />
  </joint>
  <link name="wide_stereo_gazebo_r_stereo_camera_optical_frame" />
  <joint name="narrow_stereo_frame_joint" type="fixed">
    <origin rpy="0.0   0.0   0.0" xyz="0.0 0.06 0.0305" />
    <parent link="double_stereo_link" />
    <child link="narrow_stereo_link" />
  </joint>
  <link name="narrow_stereo_link">
    <inertial>
      <mass value="0.1" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
  </link>
  <joint name="narrow_stereo_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_link" />
    <child link="narrow_stereo_optical_frame" />
  </joint>
  <link name="narrow_stereo_optical_frame" type="camera" />
  <joint name="narrow_stereo_gazebo_l_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="narrow_stereo_link" />
    <child link="narrow_stereo_gazebo_l_stereo_camera_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_l_stereo_camera_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="narrow_stereo_gazebo_l_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_gazebo_l_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_l_stereo_camera_optical_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_l_stereo_camera_optical_frame" />
  <joint name="narrow_stereo_gazebo_r_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.09 0.0" />
    <parent link="narrow_stereo_gazebo_l_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_r_stereo_camera_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_r_stereo_camera_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="narrow_stereo_gazebo_r_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_gazebo_r_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_r_stereo_camera_optical_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_r_stereo_camera_optical_frame" />
  <joint name="laser_tilt_mount_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="0.65" lower="-0.7854" upper="1.48353" velocity="10.0" />
    <origin rpy="0 0 0" xyz="0.09893 0 0.227" />
    <parent link="torso_lift_link" />
    <child link="laser_tilt_mount_link" />
  </joint>
  <link name="laser_tilt_mount_link">
    <inertial>
      <mass value="0.05" />
      <origin rpy="0 0 0" xyz="-0.03 0 -0.03" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="laser_tilt_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0 0 0.03" />
    <parent link="laser_tilt_mount_link" />
    <child link="laser_tilt_link" />
  </joint>
  <link name="laser_tilt_link" type="laser">
    <inertial>
      <mass value="0.001" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.0 -0.188 0.0" />
    <parent link="torso_lift_link" />
    <child link="r_shoulder_pan_link" />
    <limit effort="30" lower="-2.2853981634" upper="0.714601836603" velocity="2.088" />
  </joint>
  <link name="r_shoulder_pan_link">
    <inertial>
      <mass value="25.799322" />
      <origin rpy="0 0 0" xyz="-0.001201 0.024513 -0.098231" />
      <inertia ixx="0.866179142480" ixy="-0.06086507933" ixz="-0.12118061183" iyy="0.87421714893" iyz="-0.05886609911" izz="0.27353821674" />
    </inertial>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-0.5236" upper="1.3963" velocity="2.082" />
    <origin rpy="0 0 0" xyz="0.1 0 0" />
    <parent link="r_shoulder_pan_link" />
    <child link="r_shoulder_lift_link" />
  </joint>
  <link name="r_shoulder_lift_link">
    <inertial>
      <mass value="2.74988" />
      <origin rpy="0 0 0" xyz="0.02195 -0.02664 -0.03127" />
      <inertia ixx="0.02105584615" ixy="0.00496704022" ixz="-0.00194808955" iyy="0.02127223737" iyz="0.00110425490" izz="0.01975753814" />
    </inertial>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_shoulder_lift_link" />
    <child link="r_upper_arm_roll_link" />
    <limit effort="30" lower="-3.9" upper="0.8" velocity="3.27" />
  </joint>
  <link name="r_upper_arm_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin rpy="0 0 0" xyz="0.0 0 0" />
      <inertia ixx="0.01" ixy="0.00" ixz="0.00" iyy="0.01" iyz="0.00" izz="0.01" />
    </inertial>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_upper_arm_roll_link" />
    <child link="r_upper_arm_link" />
  </joint>
  <link name="r_upper_arm_link">
    <inertial>
      <mass value="6.01769" />
      <origin xyz="0.21398 -0.01621 -0.0002" />
      <inertia ixx="0.01537748957" ixy="0.00375711247" ixz="-0.00070852914" iyy="0.0747367044" iyz="-0.0001793645" izz="0.07608763307" />
    </inertial>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="30" velocity="3.6" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_elbow_flex_link" />
    <child link="r_forearm_roll_link" />
  </joint>
  <link name="r_forearm_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0.00" ixz="0.00" iyy="0.01" iyz="0.00" izz="0.01" />
    </inertial>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-2.3213" upper="0.00" velocity="3.3" />
    <origin rpy="0 0 0" xyz="0.4 0 0" />
    <parent link="r_upper_arm_link" />
    <child link="r_elbow_flex_link" />
  </joint>
  <link name="r_elbow_flex_link">
    <inertial>
      <mass value="1.90327" />
      <origin xyz="0.01014 0.00032 -0.01211" />
      <inertia ixx="0.00346541989" ixy="0.00004066825" ixz="0.00043171614" iyy="0.00441606455" iyz="-0.00003968914" izz="0.00359156824" />
    </inertial>
  </link>
  <joint name="r_forearm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_forearm_roll_link" />
    <child link="r_forearm_link" />
  </joint>
  <link name="r_forearm_link">
    <inertial>
      <mass value="2.57968" />
      <origin xyz="0.18791 -0.00017 -0.00912" />
      <inertia ixx="0.00364857222" ixy="0.00005215877" ixz="0.00071534842" iyy="0.01507736897" iyz="-0.00001310770" izz="0.01659310749" />
    </inertial>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.094" upper="0.0" velocity="3.078" />
    <origin rpy="0 0 0" xyz="0.321 0 0" />
    <parent link="r_forearm_link" />
    <child link="r_wrist_flex_link" />
  </joint>
  <link name="r_wrist_flex_link">
    <inertial>
      <mass value="0.61402" />
      <origin xyz="-0.00157 0.0 -0.00075" />
      <inertia ixx="0.00065165722" ixy="0.00000028864" ixz="0.00000303477" iyy="0.00019824443" iyz="-0.00000022645" izz="0.00064450498" />
    </inertial>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="10" velocity="3.6" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_wrist_flex_link" />
    <child link="r_wrist_roll_link" />
  </joint>
  <link name="r_wrist_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_wrist_roll_link" />
    <child link="r_gripper_palm_link" />
  </joint>
  <link name="r_gripper_palm_link">
    <inertial>
      <mass value="0.58007" />
      <origin rpy="0 0 0" xyz="0.06623 0.00053 -0.00119" />
      <inertia ixx="0.00035223921" ixy="-0.00001580476" ixz="-0.00000091750" iyy="0.00067741312" iyz="-0.00000059554" izz="0.00086563316" />
    </inertial>
  </link>
  <joint name="r_gripper_led_joint" type="fixed">
    <origin xyz="0.0513 0.0 .0244" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_led_frame" />
  </joint>
  <link name="r_gripper_led_frame" />
  <joint name="r_gripper_motor_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_motor_accelerometer_link" />
  </joint>
  <link name="r_gripper_motor_accelerometer_link">
    <inertial>
      <mass value="0.001" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.18 0 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_tool_frame" />
  </joint>
  <link name="r_gripper_tool_frame" />
  <joint name="r_gripper_l_finger_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <origin rpy="0 0 0" xyz="0.07691 0.01 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_l_finger_link" />
  </joint>
  <link name="r_gripper_l_finger_link">
    <inertial>
      <mass value="0.17126" />
      <origin rpy="0 0 0" xyz="0.03598 0.01730 -0.00164" />
      <inertia ixx="0.00007756198" ixy="0.00000149095" ixz="-0.00000983385" iyy="0.00019708305" iyz="-0.00000306125" izz="0.00018105446" />
    </inertial>
  </link>
  <joint name="r_gripper_r_finger_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.07691 -0.01 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_r_finger_link" />
  </joint>
  <link name="r_gripper_r_finger_link">
    <inertial>
      <mass value="0.17389" />
      <origin rpy="0 0 0" xyz="0.03576 -0.01736 -0.00095" />
      <inertia ixx="0.00007738410" ixy="-0.00000209309" ixz="-0.00000836228" iyy="0.00019847383" iyz="0.00000246110" izz="0.00018106988" />
    </inertial>
  </link>
  <joint name="r_gripper_l_parallel_root_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.05891 0.031 0" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_l_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <joint name="r_gripper_r_parallel_root_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.05891 -0.031 0" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_r_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <link name="r_gripper_l_parallel_link">
    <inertial>
      <mass value="0.17126" />
      <origin rpy="0 0 0" xyz="0.03598 0.01730 -0.00164" />
      <inertia ixx="0.00007756198" ixy="0.00000149095" ixz="-0.00000983385" iyy="0.00019708305" iyz="-0.00000306125" izz="0.00018105446" />
    </inertial>
  </link>
  <link name="r_gripper_r_parallel_link">
    <inertial>
      <mass value="0.17389" />
      <origin rpy="0 0 0" xyz="0.03576 -0.01736 -0.00095" />
      <inertia ixx="0.00007738410" ixy="-0.00000209309" ixz="-0.00000836228" iyy="0.00019847383" iyz="0.00000246110" izz="0.00018106988" />
    </inertial>
  </link>
  <joint name="r_gripper_l_finger_tip_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.09137 0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_l_finger_link" />
    <child link="r_gripper_l_finger_tip_link" />
  </joint>
  <link name="r_gripper_l_finger_tip_link">
    <inertial>
      <mass value="0.04419" />
      <origin rpy="0 0 0" xyz="0.00423 0.00284 0.0" />
      <inertia ixx="0.00000837047" ixy="0.00000583632" ixz="0.0" iyy="0.00000987067" iyz="0.0" izz="0.00001541768" />
    </inertial>
  </link>
  <joint name="r_gripper_r_finger_tip_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.09137 -0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_r_finger_link" />
    <child link="r_gripper_r_finger_tip_link" />
  </joint>
  <link name="r_gripper_r_finger_tip_link">
    <inertial>
      <mass value="0.04419" />
      <origin rpy="0 0 0" xyz="0.00423 -0.00284 0.0" />
      <inertia ixx="0.00000837047" ixy="-0.00000583632" ixz="0.0" iyy="0.00000987067" iyz="0.0" izz="0.00001541768" />
    </inertial>
  </link>
  <joint name="r_gripper_joint" type="fixed">
    <parent link="r_gripper_r_finger_tip_link" />
    <child link="r_gripper_l_finger_tip_frame" />
    <axis xyz="0 1 0" />
    <limit effort="1000.0" lower="0.0" upper="0.09" velocity="0.2" />
  </joint>
  <link name="r_gripper_l_finger_tip_frame" />
  <joint name="l_shoulder_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.0 0.188 0.0" />
    <parent link="torso_lift_link" />
    <child link="l_shoulder_pan_link" />
    <limit effort="30" lower="-0.714601836603" upper="2.2853981634" velocity="2.088" />
  </joint>
  <link name="l_shoulder_pan_link">
    <inertial>
      <mass value="25.799322" />
      <origin rpy="0 0 0" xyz="-0.001201 0.024513 -0.098231" />
      <inertia ixx="0.866179142480" ixy="-0.06086507933" ixz="-0.12118061183" iyy="0.87421714893" iyz="-0.05886609911" izz="0.27353821674" />
    </inertial>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-0.5236" upper="1.3963" velocity="2.082" />
    <origin rpy="0 0 0" xyz="0.1 0 0" />
    <parent link="l_shoulder_pan_link" />
    <child link="l_shoulder_lift_link" />
  </joint>
  <link name="l_shoulder_lift_link">
    <inertial>
      <mass value="2.74988" />
      <origin rpy="0 0 0" xyz="0.02195 -0.02664 -0.03127" />
      <inertia ixx="0.02105584615" ixy="0.00496704022" ixz="-0.00194808955" iyy="0.02127223737" iyz="0.00110425490" izz="0.01975753814" />
    </inertial>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_shoulder_lift_link" />
    <child link="l_upper_arm_roll_link" />
    <limit effort="30" lower="-0.8" upper="3.9" velocity="3.27" />
  </joint>
  <link name="l_upper_arm_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin rpy="0 0 0" xyz="0.0 0 0" />
      <inertia ixx="0.01" ixy="0.00" ixz="0.00" iyy="0.01" iyz="0.00" izz="0.01" />
    </inertial>
  </link>
  <joint name="l_upper_arm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_upper_arm_roll_link" />
    <child link="l_upper_arm_link" />
  </joint>
  <link name="l_upper_arm_link">
    <inertial>
      <mass value="6.01769" />
      <origin xyz="0.21405 0.01658 -0.00057" />
      <inertia ixx="0.01530603856" ixy="-0.00339324862" ixz="0.00060765455" iyy="0.07473694455" iyz="-0.00019953729" izz="0.07601594191" />
    </inertial>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="30" velocity="3.6" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_elbow_flex_link" />
    <child link="l_forearm_roll_link" />
  </joint>
  <link name="l_forearm_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0.00" ixz="0.00" iyy="0.01" iyz="0.00" izz="0.01" />
    </inertial>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-2.3213" upper="0.00" velocity="3.3" />
    <origin rpy="0 0 0" xyz="0.4 0 0" />
    <parent link="l_upper_arm_link" />
    <child link="l_elbow_flex_link" />
  </joint>
  <link name="l_elbow_flex_link">
    <inertial>
      <mass value="1.90327" />
      <origin xyz="0.01014 0.00032 -0.01211" />
      <inertia ixx="0.00346541989" ixy="0.00004066825" ixz="0.00043171614" iyy="0.00441606455" iyz="-0.00003968914" izz="0.00359156824" />
    </inertial>
  </link>
  <joint name="l_forearm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_forearm_roll_link" />
    <child link="l_forearm_link" />
  </joint>
  <link name="l_forearm_link">
    <inertial>
      <mass value="2.57968" />
      <origin xyz="0.18791 -0.00017 -0.00912" />
      <inertia ixx="0.00364857222" ixy="0.00005215877" ixz="0.00071534842" iyy="0.01507736897" iyz="-0.00001310770" izz="0.01659310749" />
    </inertial>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.094" upper="0.0" velocity="3.078" />
    <origin rpy="0 0 0" xyz="0.321 0 0" />
    <parent link="l_forearm_link" />
    <child link="l_wrist_flex_link" />
  </joint>
  <link name="l_wrist_flex_link">
    <inertial>
      <mass value="0.61402" />
      <origin xyz="-0.00157 0.0 -0.00075" />
      <inertia ixx="0.00065165722" ixy="0.00000028864" ixz="0.00000303477" iyy="0.00019824443" iyz="-0.00000022645" izz="0.00064450498" />
    </inertial>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="10" velocity="3.6" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_wrist_flex_link" />
    <child link="l_wrist_roll_link" />
  </joint>
  <link name="l_wrist_roll_link">
    <inertial>
      <mass value="0.1" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01" />
    </inertial>
  </link>
  <joint name="l_gripper_palm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_wrist_roll_link" />
    <child link="l_gripper_palm_link" />
  </joint>
  <link name="l_gripper_palm_link">
    <inertial>
      <mass value="0.58007" />
      <origin rpy="0 0 0" xyz="0.06623 0.00053 -0.00119" />
      <inertia ixx="0.00035223921" ixy="-0.00001580476" ixz="-0.00000091750" iyy="0.00067741312" iyz="-0.00000059554" izz="0.00086563316" />
    </inertial>
  </link>
  <joint name="l_gripper_led_joint" type="fixed">
    <origin xyz="0.0513 0.0 .0244" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_led_frame" />
  </joint>
  <link name="l_gripper_led_frame" />
  <joint name="l_gripper_motor_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_motor_accelerometer_link" />
  </joint>
  <link name="l_gripper_motor_accelerometer_link">
    <inertial>
      <mass value="0.001" />
      <origin rpy="0 0 0" xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.18 0 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_tool_frame" />
  </joint>
  <link name="l_gripper_tool_frame" />
  <joint name="l_gripper_l_finger_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <origin rpy="0 0 0" xyz="0.07691 0.01 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_l_finger_link" />
  </joint>
  <link name="l_gripper_l_finger_link">
    <inertial>
      <mass value="0.17126" />
      <origin rpy="0 0 0" xyz="0.03598 0.01730 -0.00164" />
      <inertia ixx="0.00007756198" ixy="0.00000149095" ixz="-0.00000983385" iyy="0.00019708305" iyz="-0.00000306125" izz="0.00018105446" />
    </inertial>
  </link>
  <joint name="l_gripper_r_finger_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.07691 -0.01 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_r_finger_link" />
  </joint>
  <link name="l_gripper_r_finger_link">
    <inertial>
      <mass value="0.17389" />
      <origin rpy="0 0 0" xyz="0.03576 -0.01736 -0.00095" />
      <inertia ixx="0.00007738410" ixy="-0.00000209309" ixz="-0.00000836228" iyy="0.00019847383" iyz="0.00000246110" izz="0.00018106988" />
    </inertial>
  </link>
  <joint name="l_gripper_l_parallel_root_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.05891 0.031 0" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_l_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <joint name="l_gripper_r_parallel_root_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.05891 -0.031 0" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_r_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <link name="l_gripper_l_parallel_link">
    <inertial>
      <mass value="0.17126" />
      <origin rpy="0 0 0" xyz="0.03598 0.01730 -0.00164" />
      <inertia ixx="0.00007756198" ixy="0.00000149095" ixz="-0.00000983385" iyy="0.00019708305" iyz="-0.00000306125" izz="0.00018105446" />
    </inertial>
  </link>
  <link name="l_gripper_r_parallel_link">
    <inertial>
      <mass value="0.17389" />
      <origin rpy="0 0 0" xyz="0.03576 -0.01736 -0.00095" />
      <inertia ixx="0.00007738410" ixy="-0.00000209309" ixz="-0.00000836228" iyy="0.00019847383" iyz="0.00000246110" izz="0.00018106988" />
    </inertial>
  </link>
  <joint name="l_gripper_l_finger_tip_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.09137 0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_l_finger_link" />
    <child link="l_gripper_l_finger_tip_link" />
  </joint>
  <link name="l_gripper_l_finger_tip_link">
    <inertial>
      <mass value="0.04419" />
      <origin rpy="0 0 0" xyz="0.00423 0.00284 0.0" />
      <inertia ixx="0.00000837047" ixy="0.00000583632" ixz="0.0" iyy="0.00000987067" iyz="0.0" izz="0.00001541768" />
    </inertial>
  </link>
  <joint name="l_gripper_r_finger_tip_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.09137 -0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_r_finger_link" />
    <child link="l_gripper_r_finger_tip_link" />
  </joint>
  <link name="l_gripper_r_finger_tip_link">
    <inertial>
      <mass value="0.04419" />
      <origin rpy="0 0 0" xyz="0.00423 -0.00284 0.0" />
      <inertia ixx="0.00000837047" ixy="-0.00000583632" ixz="0.0" iyy="0.00000987067" iyz="0.0" izz="0.00001541768" />
    </inertial>
  </link>
  <joint name="l_gripper_joint" type="fixed">
    <parent link="l_gripper_r_finger_tip_link" />
    <child link="l_gripper_l_finger_tip_frame" />
    <axis xyz="0 1 0" />
    <limit effort="1000.0" lower="0.0" upper="0.09" velocity="0.2" />
  </joint>
  <link name="l_gripper_l_finger_tip_frame" />
  <joint name="l_forearm_cam_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 -0.562868683768 0" xyz=".135 0 .044" />
    <parent link="l_forearm_roll_link" />
    <child link="l_forearm_cam_frame" />
  </joint>
  <link name="l_forearm_cam_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="l_forearm_cam_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="l_forearm_cam_frame" />
    <child link="l_forearm_cam_optical_frame" />
  </joint>
  <link name="l_forearm_cam_optical_frame" />
  <joint name="r_forearm_cam_frame_joint" type="fixed">
    <origin rpy="1.57079632679 -0.562868683768 0" xyz=".135 0 .044" />
    <parent link="r_forearm_roll_link" />
    <child link="r_forearm_cam_frame" />
  </joint>
  <link name="r_forearm_cam_frame">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.001" iyz="0.0" izz="0.001" />
    </inertial>
  </link>
  <joint name="r_forearm_cam_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="r_forearm_cam_frame" />
    <child link="r_forearm_cam_optical_frame" />
  </joint>
  <link name="r_forearm_cam_optical_frame" />
</robot>
