<?xml version="1.0"?>
<!-- The head of docs/first-robot.md: a small pan–tilt with a camera whose centre of mass sits
     2 cm in front of the tilt axis and 3 cm above it, in the plane of both axes (so the pan and
     tilt inertias do not couple: M12 = 0, four TS rules). Masses and inertias of solid boxes.
     Written for tiago-ftc (MIT). -->
<robot name="my_pantilt">
  <link name="base_link"/>
  <link name="pan_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8e-5" ixy="0" ixz="0" iyy="8e-5" iyz="0" izz="6e-5"/>
    </inertial>
  </link>
  <link name="tilt_link">
    <inertial>
      <origin xyz="0.02 0 0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2.5e-4" ixy="0" ixz="0" iyy="1.5e-4" iyz="0" izz="2.5e-4"/>
    </inertial>
  </link>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="pan_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="3.0" velocity="3.0"/>
  </joint>
  <joint name="tilt_joint" type="revolute">
    <parent link="pan_link"/>
    <child link="tilt_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="3.0" velocity="3.0"/>
  </joint>
</robot>
