<!-- A made-up head for the tests: a camera hanging from a ceiling mount (the base flipped, the tilt about x), not a published robot. -->
<robot name="hanging_cam">
  <link name="mount"/>
  <link name="yaw_link">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.3"/>
      <inertia ixx="2e-4" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="yaw" type="revolute">
    <origin xyz="0 0 2.0" rpy="3.14159265 0 0"/><parent link="mount"/><child link="yaw_link"/><axis xyz="0 0 1"/>
    <limit effort="2.0" lower="-3.0" upper="3.0" velocity="3.0"/></joint>
  <link name="roll_link">
    <inertial><origin xyz="0.0 0.01 0.06"/><mass value="0.6"/>
      <inertia ixx="8e-4" ixy="0" ixz="0" iyy="6e-4" iyz="0" izz="4e-4"/></inertial>
  </link>
  <joint name="pitch" type="revolute">
    <origin xyz="0 0 0.05" rpy="0 0 0"/><parent link="yaw_link"/><child link="roll_link"/><axis xyz="1 0 0"/>
    <limit effort="2.0" lower="-0.8" upper="0.8" velocity="3.0"/></joint>
</robot>
