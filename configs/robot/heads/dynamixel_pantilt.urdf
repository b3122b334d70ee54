<?xml version="1.0"?>
<!-- A Dynamixel pan–tilt head as labs build them: two XM430-W350 servos (0.082 kg, 4.1 N·m
     stall, 46 rev/min) in aluminium brackets, a USB camera on the tilt bracket with its centre
     of mass 2 cm in front of the tilt axis, 5 mm to the side and 3 cm above it, as real cameras
     sit. Masses and inertias are of solid boxes of the parts' sizes. Written for tiago-ftc
     (MIT). -->
<robot name="dynamixel_pantilt">
  <link name="base_link"/>
  <link name="pan_link">
    <!-- tilt servo (0.082 kg) and the U bracket (0.04 kg) -->
    <inertial>
      <origin xyz="0.0 0.0 0.035" rpy="0 0 0"/>
      <mass value="0.122"/>
      <inertia ixx="4.2e-5" ixy="0" ixz="0" iyy="3.6e-5" iyz="0" izz="2.9e-5"/>
    </inertial>
  </link>
  <link name="tilt_link">
    <!-- camera (0.12 kg) and its bracket (0.03 kg), lumped: COM off both axes -->
    <inertial>
      <origin xyz="0.02 0.005 0.03" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="1.1e-4" ixy="0" ixz="0" iyy="6.0e-5" iyz="0" izz="1.2e-4"/>
    </inertial>
  </link>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="pan_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="3.0" velocity="4.8"/>
  </joint>
  <joint name="tilt_joint" type="revolute">
    <parent link="pan_link"/>
    <child link="tilt_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047" upper="1.047" effort="3.0" velocity="4.8"/>
  </joint>
</robot>
