<?xml version="1.0"?>
<!-- Kinematic and inertial elements of Gepetto/example-robot-data@39aa94379908fa743da90b21dc9e1fb8308f746b:robots/tiago_pro_description/robots/tiago_pro.urdf (BSD-3-Clause); visuals, collisions and simulator tags removed by scripts/strip_urdf.py. -->
<robot name="tiago_pro">
  <link name="sellion_link" />
  <joint name="sellion_joint" type="fixed">
    <origin rpy="-1.5707963267948966 0 0" xyz="0.04 0.09205 0" />
    <child link="sellion_link" />
    <parent link="head_2_link" />
  </joint>
  <link name="base_rear_laser_link" type="laser">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.02559000000 -0.00056000000 -0.05732000000" />
      <mass value="0.28922000000" />
      <inertia ixx="0.00002628919" ixy="0.00000024298" ixz="-0.00000368129" iyy="0.00003374542" iyz="-0.00000001330" izz="0.00005832599" />
    </inertial>
  </link>
  <joint name="base_rear_laser_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="-3.141592653589793 0 2.356194490192345" xyz="-0.27512 0.18297 0.13244" />
    <parent link="base_link" />
    <child link="base_rear_laser_link" />
  </joint>
  <link name="base_front_laser_link" type="laser">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.02559000000 -0.00056000000 -0.05732000000" />
      <mass value="0.28922000000" />
      <inertia ixx="0.00002628919" ixy="0.00000024298" ixz="-0.00000368129" iyy="0.00003374542" iyz="-0.00000001330" izz="0.00005832599" />
    </inertial>
  </link>
  <joint name="base_front_laser_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="-3.141592653589793 0 -0.7853981633974483" xyz="0.27512 -0.18297 0.13244" />
    <parent link="base_link" />
    <child link="base_front_laser_link" />
  </joint>
  <joint name="virtual_base_laser_joint" type="fixed">
    <parent link="base_link" />
    <child link="virtual_base_laser_link" />
    <origin rpy="0 0 0" xyz="0 0 0.13244" />
  </joint>
  <link name="virtual_base_laser_link" />
  <link name="base_imu_link" />
  <joint name="base_imu_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_imu_link" />
    <origin rpy="0 0 1.5707963267948966" xyz="-0.287 0 0.092163" />
  </joint>
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0026742 0.00027459 0.086363" />
      <mass value="34.047" />
      <inertia ixx="0.22777" ixy="0.00035979" ixz="0.00015269" iyy="0.29991" iyz="1.7872E-05" izz="0.46036" />
    </inertial>
  </link>
  <link name="base_footprint" />
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.0762" />
    <child link="base_link" />
    <parent link="base_footprint" />
  </joint>
  <link name="base_dock_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0037082 1.5226E-18 -4.1633E-17" />
      <mass value="0.032242" />
      <inertia ixx="2.1302E-05" ixy="-1.0461E-21" ixz="6.6555E-22" iyy="1.2058E-05" iyz="-1.9453E-21" izz="1.0058E-05" />
    </inertial>
  </link>
  <joint name="base_dock" type="fixed">
    <origin rpy="0 0 0" xyz="0.3535 0 0.0596" />
    <parent link="base_link" />
    <child link="base_dock_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="base_antenna_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.027807 -0.0085125 0.015138" />
      <mass value="0.02311" />
      <inertia ixx="2.3107E-06" ixy="5.0914e-06" ixz="8.5605E-08" iyy="1.7384E-05" iyz="-2.6206e-08" izz="1.8542E-05" />
    </inertial>
  </link>
  <joint name="base_antenna_right_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.2015 -0.13 0.2165" />
    <parent link="base_link" />
    <child link="base_antenna_right_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="base_antenna_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.027807 0.0085125 0.015138" />
      <mass value="0.02311" />
      <inertia ixx="2.3107E-06" ixy="-5.0914e-06" ixz="8.5605E-08" iyy="1.7384E-05" iyz="2.6206e-08" izz="1.8542E-05" />
    </inertial>
  </link>
  <joint name="base_antenna_left_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.2015 0.13 0.2165" />
    <parent link="base_link" />
    <child link="base_antenna_left_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="suspension_front_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.058182 -0.0043908 -0.0057695" />
      <mass value="1.2879" />
      <inertia ixx="0.0015947" ixy="-0.00013183" ixz="1.7315E-05" iyy="0.00060158" iyz="-6.0731e-05" izz="0.0015861" />
    </inertial>
  </link>
  <joint name="suspension_front_right_joint" type="fixed">
    <origin rpy="0 0 -1.5707963267948966" xyz="0.244 -0.1725 0" />
    <parent link="base_link" />
    <child link="suspension_front_right_link" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="wheel_front_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="5.4922e-09 6.9775e-05 0.011144" />
      <mass value="0.70767" />
      <inertia ixx="0.00035492" ixy="7.5685e-13" ixz="3.8795E-11" iyy="0.00035529" iyz="-2.0284e-07" izz="0.00040131" />
    </inertial>
  </link>
  <joint name="wheel_front_right_joint" type="continuous">
    <origin rpy="-1.5707963267948966 0 1.5707963267948966" xyz="0.050675 0 0" />
    <parent link="suspension_front_right_link" />
    <child link="wheel_front_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="13.123359580052492" />
  </joint>
  <link name="suspension_front_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.058182 0.0043908 -0.0057695" />
      <mass value="1.2879" />
      <inertia ixx="0.0015947" ixy="0.00013183" ixz="1.7315E-05" iyy="0.00060158" iyz="6.0731e-05" izz="0.0015861" />
    </inertial>
  </link>
  <joint name="suspension_front_left_joint" type="fixed">
    <origin rpy="0 0 1.5707963267948966" xyz="0.244 0.1725 0" />
    <parent link="base_link" />
    <child link="suspension_front_left_link" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="wheel_front_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="5.4922e-09 -6.9775e-05 -0.011144" />
      <mass value="0.70767" />
      <inertia ixx="0.00035492" ixy="7.5685e-13" ixz="3.8795E-11" iyy="0.00035529" iyz="-2.0284e-07" izz="0.00040131" />
    </inertial>
  </link>
  <joint name="wheel_front_left_joint" type="continuous">
    <origin rpy="-1.5707963267948966 0 -1.5707963267948966" xyz="0.050675 0 0" />
    <parent link="suspension_front_left_link" />
    <child link="wheel_front_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="13.123359580052492" />
  </joint>
  <link name="suspension_rear_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.058182 0.0043908 -0.0057695" />
      <mass value="1.2879" />
      <inertia ixx="0.0015947" ixy="0.00013183" ixz="1.7315E-05" iyy="0.00060158" iyz="6.0731e-05" izz="0.0015861" />
    </inertial>
  </link>
  <joint name="suspension_rear_right_joint" type="fixed">
    <origin rpy="0 0 -1.5707963267948966" xyz="-0.244 -0.1725 0" />
    <parent link="base_link" />
    <child link="suspension_rear_right_link" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="wheel_rear_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-5.4922e-09 -6.9775e-05 0.011144" />
      <mass value="0.70767" />
      <inertia ixx="0.00035492" ixy="-7.5685e-13" ixz="3.8795E-11" iyy="0.00035529" iyz="2.0284e-07" izz="0.00040131" />
    </inertial>
  </link>
  <joint name="wheel_rear_right_joint" type="continuous">
    <origin rpy="-1.5707963267948966 0 1.5707963267948966" xyz="0.050675 0 0" />
    <parent link="suspension_rear_right_link" />
    <child link="wheel_rear_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="13.123359580052492" />
  </joint>
  <link name="suspension_rear_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.058182 -0.0043908 -0.0057695" />
      <mass value="1.2879" />
      <inertia ixx="0.0015947" ixy="-0.00013183" ixz="1.7315E-05" iyy="0.00060158" iyz="-6.0731e-05" izz="0.0015861" />
    </inertial>
  </link>
  <joint name="suspension_rear_left_joint" type="fixed">
    <origin rpy="0 0 1.5707963267948966" xyz="-0.244 0.1725 0" />
    <parent link="base_link" />
    <child link="suspension_rear_left_link" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="wheel_rear_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-5.4922e-09 6.9775e-05 -0.011144" />
      <mass value="0.70767" />
      <inertia ixx="0.00035492" ixy="-7.5685e-13" ixz="3.8795E-11" iyy="0.00035529" iyz="2.0284e-07" izz="0.00040131" />
    </inertial>
  </link>
  <joint name="wheel_rear_left_joint" type="continuous">
    <origin rpy="-1.5707963267948966 0 -1.5707963267948966" xyz="0.050675 0 0" />
    <parent link="suspension_rear_left_link" />
    <child link="wheel_rear_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="13.123359580052492" />
  </joint>
  <link name="torso_base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.043624513712351 -5.47054746000779E-05 0.0277532809798974" />
      <mass value="1.00223030186675" />
      <inertia ixx="0.00660602943010985" ixy="3.32767644990319E-05" ixz="-0.000408545705396379" iyy="0.00690807320580873" iyz="8.29177467923023E-06" izz="0.0122016808119362" />
    </inertial>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.0245 0 0.215" />
    <parent link="base_link" />
    <child link="torso_base_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_fixed_column_link" />
  <joint name="torso_fixed_column_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.028 0 0.205" />
    <parent link="base_link" />
    <child link="torso_fixed_column_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="3.24266045177967" />
      <inertia ixx="0.0295369723560087" ixy="-7.85101789883696E-07" ixz="-8.58576921315497E-05" iyy="0.0170989395656347" iyz="-8.17944373020342E-06" izz="0.0290055792681799" />
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0 0 0.5545" />
    <parent link="torso_base_link" />
    <child link="torso_lift_link" />
    <axis xyz="0 0 1" />
    <limit effort="2000" lower="0" upper="0.35" velocity="0.035" />
  </joint>
  <link name="torso_head_link">
    <inertial>
      <origin rpy="0 0 0" xyz="3.22658566531686E-16 -5.67885640993557E-18 -0.00811522365001816" />
      <mass value="0.19541960582329" />
      <inertia ixx="0.000439179732174765" ixy="5.76286393008048E-20" ixz="1.09094748941927E-18" iyy="0.000498456551929403" iyz="-1.60059406264224E-19" izz="0.000881920896131913" />
    </inertial>
  </link>
  <joint name="torso_head_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.0399999999999999" />
    <parent link="torso_lift_link" />
    <child link="torso_head_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_arm_left_link" />
  <joint name="torso_arm_left_joint" type="fixed">
    <origin rpy="-2.06788770984932 0 -1.22173047639603" xyz="0.0898413194899453 0.159181203216899 -0.0920547375491735" />
    <parent link="torso_lift_link" />
    <child link="torso_arm_left_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_arm_right_link" />
  <joint name="torso_arm_right_joint" type="fixed">
    <origin rpy="-2.06788770984932 0 -1.91986217719377" xyz="0.0898413194899453 -0.1591812032169 -0.0920547375491731" />
    <parent link="torso_lift_link" />
    <child link="torso_arm_right_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0037459 -4.6685E-05 0.1055" />
      <mass value="0.15566" />
      <inertia ixx="0.0005208" ixy="3.0453E-07" ixz="-6.1005E-05" iyy="0.00035021" iyz="5.8627E-07" izz="0.00033341" />
    </inertial>
  </link>
  <joint name="head_1_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="torso_head_link" />
    <child link="head_1_link" />
    <axis xyz="0 0 1" />
    <limit effort="5.197" lower="-1.309" upper="1.309" velocity="3.0" />
  </joint>
  <link name="head_2_link">
    <inertial>
      <origin rpy="1.5707963267948966 0 0" xyz="-0.00875103486217405 0.114127350051331 -0.000389070804431699" />
      <mass value="0.846359357446667" />
      <inertia ixx="0.00623850186261437" ixy="-0.000550112126953165" ixz="-9.403405403969E-06" iyy="0.0050320204467172" iyz="-5.68886635279132E-06" izz="0.0024981099013485" />
    </inertial>
  </link>
  <joint name="head_2_joint" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0.0425 0 0.10585" />
    <parent link="head_1_link" />
    <child link="head_2_link" />
    <axis xyz="0 0 1" />
    <limit effort="2.77" lower="-1.0472" upper="0.34907" velocity="3.0" />
  </joint>
  <joint name="head_front_camera_joint" type="fixed">
    <origin rpy="-1.5708 0 0" xyz="0.0416 0.1555 0" />
    <parent link="head_2_link" />
    <child link="head_front_camera_bottom_screw_frame" />
  </joint>
  <link name="head_front_camera_bottom_screw_frame" />
  <joint name="head_front_camera_link_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.010600000000000002 0.0175 0.0125" />
    <parent link="head_front_camera_bottom_screw_frame" />
    <child link="head_front_camera_link" />
  </joint>
  <link name="head_front_camera_link">
    <inertial>
      <mass value="0.075" />
      <origin xyz="0.0019 -0.01244 0.00025 " />
      <inertia ixx="0.00005" ixy="0.0" ixz="0.0" iyy="0.00001" iyz="0.0" izz="0.00005" />
    </inertial>
  </link>
  <link name="arm_left_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0043916 0.016184 0.15576" />
      <mass value="1.1325" />
      <inertia ixx="0.0025497" ixy="2.6206E-05" ixz="6.2082E-05" iyy="0.0023517" iyz="-0.00020617" izz="0.00097131" />
    </inertial>
  </link>
  <joint name="arm_left_1_joint" type="revolute">
    <origin rpy="-2.0679 0.0 -1.2217" xyz="0.08976 0.15918 -0.092008" />
    <parent link="torso_lift_link" />
    <child link="arm_left_1_link" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-0.5235987755982988" upper="4.71238898038469" velocity="2.5" />
  </joint>
  <link name="arm_left_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.01786 -0.11956 -0.032097" />
      <mass value="1.0436" />
      <inertia ixx="0.0015021" ixy="0.00011264" ixz="1.0692E-05" iyy="0.00088017" iyz="-0.00015843" izz="0.0016021" />
    </inertial>
  </link>
  <joint name="arm_left_2_joint" type="revolute">
    <origin rpy="-1.57079632679489 0 -1.5707963267949" xyz="0.0371099999999995 0.02 0.18" />
    <parent link="arm_left_1_link" />
    <child link="arm_left_2_link" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-2.443460952792061" upper="1.1344640137963142" velocity="2.5" />
  </joint>
  <link name="arm_left_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.016184 -0.0043916 0.13565" />
      <mass value="1.1325" />
      <inertia ixx="0.0023517" ixy="-2.6206E-05" ixz="-0.00020617" iyy="0.0025497" iyz="-6.2082E-05" izz="0.00097131" />
    </inertial>
  </link>
  <joint name="arm_left_3_joint" type="revolute">
    <origin rpy="1.5707963267949 0 0" xyz="0.019999999999999 -0.17011 -0.037110000000001" />
    <parent link="arm_left_2_link" />
    <child link="arm_left_3_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="2.5" />
  </joint>
  <link name="arm_left_4_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01786 0.11956 -0.032097" />
      <mass value="1.0436" />
      <inertia ixx="0.0015021" ixy="0.00011264" ixz="-1.0692E-05" iyy="0.00088017" iyz="0.00015843" izz="0.0016021" />
    </inertial>
  </link>
  <joint name="arm_left_4_joint" type="revolute">
    <origin rpy="1.57079632679489 0 0" xyz="0.0199999999999993 -0.0371100000000008 0.15989" />
    <parent link="arm_left_3_link" />
    <child link="arm_left_4_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.443460952792061" upper="1.1344640137963142" velocity="2.5" />
  </joint>
  <link name="arm_left_5_link">
    <inertial>
      <origin rpy="0 0 0" xyz="1.1053306160504E-05 -0.027586177392457 0.067845360860401" />
      <mass value="0.310763344920608" />
      <inertia ixx="0.001401450896582" ixy="9.16506225733395E-08" ixz="-9.26253840796548E-08" iyy="0.001399994200261" iyz="0.000327712970358816" izz="0.000402007894416599" />
    </inertial>
  </link>
  <joint name="arm_left_5_joint" type="revolute">
    <origin rpy="-1.5707963267949 3.14 0" xyz="-0.0199999999999971 0.17011 -0.037110000000002" />
    <parent link="arm_left_4_link" />
    <child link="arm_left_5_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-3.6651914291880923" upper="1.5707963267948966" velocity="2.5" />
  </joint>
  <link name="arm_left_6_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.031765231605914 -0.006515108863227 -0.040804517366422" />
      <mass value="1.34587360139295" />
      <inertia ixx="0.001098855044306" ixy="0.000130003468892" ixz="-5.88209416784623E-06" iyy="0.001164948561169" iyz="4.20092116284985E-07" izz="0.001189837857495" />
    </inertial>
  </link>
  <joint name="arm_left_6_joint" type="revolute">
    <origin rpy="-1.5708 0 3.14" xyz="0 -0.0422 0.1654" />
    <parent link="arm_left_5_link" />
    <child link="arm_left_6_link" />
    <axis xyz="0 0 -1" />
    <limit effort="26" lower="-1.8849555921538759" upper="3.001966313430247" velocity="2.5" />
  </joint>
  <link name="arm_left_7_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00174 -0.00223 0.0083" />
      <mass value="0.12399" />
      <inertia ixx="0.00008" ixy="0.0" ixz="0.0" iyy="0.00006" iyz="0.0" izz="0.00012" />
    </inertial>
  </link>
  <joint name="arm_left_7_joint" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.07 -0.0534 -0.0422" />
    <parent link="arm_left_6_link" />
    <child link="arm_left_7_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="2.5" />
  </joint>
  <link name="arm_left_tool_link" />
  <joint name="arm_left_tool_joint" type="fixed">
    <parent link="arm_left_7_link" />
    <child link="arm_left_tool_link" />
    <origin rpy="0 0 0" xyz="0 0 0.017" />
  </joint>
  <link name="gripper_left_base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000111195944040731 -5.20000467719152E-05 0.04682714296137" />
      <mass value="0.351833020899102" />
      <inertia ixx="0.000212702588837237" ixy="-1.5724450163606E-07" ixz="4.66935789777261E-07" iyy="0.000159938323491697" iyz="-1.90446642900145E-07" izz="0.000254149142086845" />
    </inertial>
  </link>
  <joint name="gripper_left_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <parent link="arm_left_tool_link" />
    <child link="gripper_left_base_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="gripper_left_inner_finger_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-1.7347E-18 0.024759 0" />
      <mass value="0.018619" />
      <inertia ixx="4.8806E-06" ixy="-7.6762E-22" ixz="1.0244E-22" iyy="2.5471E-07" iyz="-1.1841E-21" izz="4.9573E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_inner_finger_left_joint" type="revolute">
    <origin rpy="1.5708 0.83776 -1.5708" xyz="0 -0.013977 0.078832" />
    <parent link="gripper_left_base_link" />
    <child link="gripper_left_inner_finger_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_left_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_left_outer_finger_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00128298420356912 0.0143974756929021 1.5011142385525E-15" />
      <mass value="0.0159887772377711" />
      <inertia ixx="5.98786243781872E-06" ixy="-5.21728921919786E-07" ixz="-7.65398863989897E-20" iyy="4.87250835241547E-07" iyz="-7.03393901384231E-19" izz="6.14972693188202E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_finger_joint" type="revolute">
    <origin rpy="1.5708 0.83776 -1.5708" xyz="0 -0.0288 0.0743" />
    <parent link="gripper_left_base_link" />
    <child link="gripper_left_outer_finger_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
  </joint>
  <link name="gripper_left_fingertip_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000864586242839444 0.0119290372347422 -2.732444563276E-11" />
      <mass value="0.0335029606041878" />
      <inertia ixx="3.6391786422032E-06" ixy="3.4052204633865E-07" ixz="-1.41918626749374E-14" iyy="1.70950026855986E-06" iyz="-4.24736685249643E-14" izz="2.84428135741107E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_fingertip_left_joint" type="revolute">
    <origin rpy="0 0 0.83776" xyz="0 0.05 0" />
    <parent link="gripper_left_inner_finger_left_link" />
    <child link="gripper_left_fingertip_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="-0.8028514559173916" upper="0" velocity="2" />
    <mimic joint="gripper_left_finger_joint" multiplier="-1" offset="0" />
  </joint>
  <link name="gripper_left_inner_finger_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-1.7347E-18 0.024759 0" />
      <mass value="0.018619" />
      <inertia ixx="4.8806E-06" ixy="-7.6762E-22" ixz="1.0244E-22" iyy="2.5471E-07" iyz="-1.1841E-21" izz="4.9573E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_inner_finger_right_joint" type="revolute">
    <origin rpy="1.5708 0.83776 1.5708" xyz="0 0.013977 0.078832" />
    <parent link="gripper_left_base_link" />
    <child link="gripper_left_inner_finger_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_left_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_left_outer_finger_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00128298420356912 0.0143974756929021 1.5011142385525E-15" />
      <mass value="0.0159887772377711" />
      <inertia ixx="5.98786243781872E-06" ixy="-5.21728921919786E-07" ixz="-7.65398863989897E-20" iyy="4.87250835241547E-07" iyz="-7.03393901384231E-19" izz="6.14972693188202E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_outer_finger_right_joint" type="revolute">
    <origin rpy="1.5708 0.83776 1.5708" xyz="0 0.0288 0.0743" />
    <parent link="gripper_left_base_link" />
    <child link="gripper_left_outer_finger_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_left_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_left_fingertip_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000864586242839444 0.0119290372347422 -2.732444563276E-11" />
      <mass value="0.0335029606041878" />
      <inertia ixx="3.6391786422032E-06" ixy="3.4052204633865E-07" ixz="-1.41918626749374E-14" iyy="1.70950026855986E-06" iyz="-4.24736685249643E-14" izz="2.84428135741107E-06" />
    </inertial>
  </link>
  <joint name="gripper_left_fingertip_right_joint" type="revolute">
    <origin rpy="0 0 0.83776" xyz="0 0.05 0" />
    <parent link="gripper_left_inner_finger_right_link" />
    <child link="gripper_left_fingertip_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="-0.8028514559173916" upper="0" velocity="2" />
    <mimic joint="gripper_left_finger_joint" multiplier="-1" offset="0" />
  </joint>
  <link name="arm_right_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0043916 0.016184 0.15576" />
      <mass value="1.1325" />
      <inertia ixx="0.0025497" ixy="2.6206E-05" ixz="6.2082E-05" iyy="0.0023517" iyz="-0.00020617" izz="0.00097131" />
    </inertial>
  </link>
  <joint name="arm_right_1_joint" type="revolute">
    <origin rpy="-2.0679 -0.0 -1.9198899999999999" xyz="0.08976 -0.15918 -0.092008" />
    <parent link="torso_lift_link" />
    <child link="arm_right_1_link" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-4.71238898038469" upper="0.5235987755982988" velocity="2.5" />
  </joint>
  <link name="arm_right_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.01786 -0.11956 -0.032097" />
      <mass value="1.0436" />
      <inertia ixx="0.0015021" ixy="0.00011264" ixz="1.0692E-05" iyy="0.00088017" iyz="-0.00015843" izz="0.0016021" />
    </inertial>
  </link>
  <joint name="arm_right_2_joint" type="revolute">
    <origin rpy="-1.57079632679489 0 -1.5707963267949" xyz="0.0371099999999995 0.02 0.18" />
    <parent link="arm_right_1_link" />
    <child link="arm_right_2_link" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-2.443460952792061" upper="1.1344640137963142" velocity="2.5" />
  </joint>
  <link name="arm_right_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.016184 -0.0043916 0.13565" />
      <mass value="1.1325" />
      <inertia ixx="0.0023517" ixy="-2.6206E-05" ixz="-0.00020617" iyy="0.0025497" iyz="-6.2082E-05" izz="0.00097131" />
    </inertial>
  </link>
  <joint name="arm_right_3_joint" type="revolute">
    <origin rpy="1.5707963267949 0 0" xyz="0.019999999999999 -0.17011 -0.037110000000001" />
    <parent link="arm_right_2_link" />
    <child link="arm_right_3_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="2.5" />
  </joint>
  <link name="arm_right_4_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.01786 0.11956 -0.032097" />
      <mass value="1.0436" />
      <inertia ixx="0.0015021" ixy="0.00011264" ixz="-1.0692E-05" iyy="0.00088017" iyz="0.00015843" izz="0.0016021" />
    </inertial>
  </link>
  <joint name="arm_right_4_joint" type="revolute">
    <origin rpy="1.57079632679489 0 0" xyz="0.0199999999999993 -0.0371100000000008 0.15989" />
    <parent link="arm_right_3_link" />
    <child link="arm_right_4_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.443460952792061" upper="1.1344640137963142" velocity="2.5" />
  </joint>
  <link name="arm_right_5_link">
    <inertial>
      <origin rpy="0 0 0" xyz="1.1053306160504E-05 -0.027586177392457 0.067845360860401" />
      <mass value="0.310763344920608" />
      <inertia ixx="0.001401450896582" ixy="9.16506225733395E-08" ixz="-9.26253840796548E-08" iyy="0.001399994200261" iyz="0.000327712970358816" izz="0.000402007894416599" />
    </inertial>
  </link>
  <joint name="arm_right_5_joint" type="revolute">
    <origin rpy="-1.5707963267949 3.14 0" xyz="-0.0199999999999971 0.17011 -0.037110000000002" />
    <parent link="arm_right_4_link" />
    <child link="arm_right_5_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-1.5707963267948966" upper="3.6651914291880923" velocity="2.5" />
  </joint>
  <link name="arm_right_6_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.031765231605914 -0.006515108863227 -0.040804517366422" />
      <mass value="1.34587360139295" />
      <inertia ixx="0.001098855044306" ixy="0.000130003468892" ixz="-5.88209416784623E-06" iyy="0.001164948561169" iyz="4.20092116284985E-07" izz="0.001189837857495" />
    </inertial>
  </link>
  <joint name="arm_right_6_joint" type="revolute">
    <origin rpy="-1.5708 0 3.14" xyz="0 -0.0422 0.1654" />
    <parent link="arm_right_5_link" />
    <child link="arm_right_6_link" />
    <axis xyz="0 0 -1" />
    <limit effort="26" lower="-1.8849555921538759" upper="3.001966313430247" velocity="2.5" />
  </joint>
  <link name="arm_right_7_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00174 -0.00223 0.0083" />
      <mass value="0.12399" />
      <inertia ixx="0.00008" ixy="0.0" ixz="0.0" iyy="0.00006" iyz="0.0" izz="0.00012" />
    </inertial>
  </link>
  <joint name="arm_right_7_joint" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.07 -0.0534 -0.0422" />
    <parent link="arm_right_6_link" />
    <child link="arm_right_7_link" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="2.5" />
  </joint>
  <link name="arm_right_tool_link" />
  <joint name="arm_right_tool_joint" type="fixed">
    <parent link="arm_right_7_link" />
    <child link="arm_right_tool_link" />
    <origin rpy="0 0 0" xyz="0 0 0.017" />
  </joint>
  <link name="gripper_right_base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000111195944040731 -5.20000467719152E-05 0.04682714296137" />
      <mass value="0.351833020899102" />
      <inertia ixx="0.000212702588837237" ixy="-1.5724450163606E-07" ixz="4.66935789777261E-07" iyy="0.000159938323491697" iyz="-1.90446642900145E-07" izz="0.000254149142086845" />
    </inertial>
  </link>
  <joint name="gripper_right_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <parent link="arm_right_tool_link" />
    <child link="gripper_right_base_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="gripper_right_inner_finger_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-1.7347E-18 0.024759 0" />
      <mass value="0.018619" />
      <inertia ixx="4.8806E-06" ixy="-7.6762E-22" ixz="1.0244E-22" iyy="2.5471E-07" iyz="-1.1841E-21" izz="4.9573E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_inner_finger_left_joint" type="revolute">
    <origin rpy="1.5708 0.83776 -1.5708" xyz="0 -0.013977 0.078832" />
    <parent link="gripper_right_base_link" />
    <child link="gripper_right_inner_finger_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_right_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_right_outer_finger_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00128298420356912 0.0143974756929021 1.5011142385525E-15" />
      <mass value="0.0159887772377711" />
      <inertia ixx="5.98786243781872E-06" ixy="-5.21728921919786E-07" ixz="-7.65398863989897E-20" iyy="4.87250835241547E-07" iyz="-7.03393901384231E-19" izz="6.14972693188202E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_finger_joint" type="revolute">
    <origin rpy="1.5708 0.83776 -1.5708" xyz="0 -0.0288 0.0743" />
    <parent link="gripper_right_base_link" />
    <child link="gripper_right_outer_finger_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
  </joint>
  <link name="gripper_right_fingertip_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000864586242839444 0.0119290372347422 -2.732444563276E-11" />
      <mass value="0.0335029606041878" />
      <inertia ixx="3.6391786422032E-06" ixy="3.4052204633865E-07" ixz="-1.41918626749374E-14" iyy="1.70950026855986E-06" iyz="-4.24736685249643E-14" izz="2.84428135741107E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_fingertip_left_joint" type="revolute">
    <origin rpy="0 0 0.83776" xyz="0 0.05 0" />
    <parent link="gripper_right_inner_finger_left_link" />
    <child link="gripper_right_fingertip_left_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="-0.8028514559173916" upper="0" velocity="2" />
    <mimic joint="gripper_right_finger_joint" multiplier="-1" offset="0" />
  </joint>
  <link name="gripper_right_inner_finger_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-1.7347E-18 0.024759 0" />
      <mass value="0.018619" />
      <inertia ixx="4.8806E-06" ixy="-7.6762E-22" ixz="1.0244E-22" iyy="2.5471E-07" iyz="-1.1841E-21" izz="4.9573E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_inner_finger_right_joint" type="revolute">
    <origin rpy="1.5708 0.83776 1.5708" xyz="0 0.013977 0.078832" />
    <parent link="gripper_right_base_link" />
    <child link="gripper_right_inner_finger_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_right_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_right_outer_finger_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00128298420356912 0.0143974756929021 1.5011142385525E-15" />
      <mass value="0.0159887772377711" />
      <inertia ixx="5.98786243781872E-06" ixy="-5.21728921919786E-07" ixz="-7.65398863989897E-20" iyy="4.87250835241547E-07" iyz="-7.03393901384231E-19" izz="6.14972693188202E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_outer_finger_right_joint" type="revolute">
    <origin rpy="1.5708 0.83776 1.5708" xyz="0 0.0288 0.0743" />
    <parent link="gripper_right_base_link" />
    <child link="gripper_right_outer_finger_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="0" upper="0.8028514559173916" velocity="2" />
    <mimic joint="gripper_right_finger_joint" multiplier="1" offset="0" />
  </joint>
  <link name="gripper_right_fingertip_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.000864586242839444 0.0119290372347422 -2.732444563276E-11" />
      <mass value="0.0335029606041878" />
      <inertia ixx="3.6391786422032E-06" ixy="3.4052204633865E-07" ixz="-1.41918626749374E-14" iyy="1.70950026855986E-06" iyz="-4.24736685249643E-14" izz="2.84428135741107E-06" />
    </inertial>
  </link>
  <joint name="gripper_right_fingertip_right_joint" type="revolute">
    <origin rpy="0 0 0.83776" xyz="0 0.05 0" />
    <parent link="gripper_right_inner_finger_right_link" />
    <child link="gripper_right_fingertip_right_link" />
    <axis xyz="0 0 1" />
    <limit effort="0.1" lower="-0.8028514559173916" upper="0" velocity="2" />
    <mimic joint="gripper_right_finger_joint" multiplier="-1" offset="0" />
  </joint>
</robot>
