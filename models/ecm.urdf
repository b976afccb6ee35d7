<?xml version="1.0"?>
<!-- ECM: written by rigidcal (sim/urdf_arm.cc, ArmUrdf) from the modified-DH table of
     kinematics/dvrk_kinematics.cc (../shared/facts.md). Do not edit: regenerate with
     rigidcal_write_models. Link i's frame is DH frame i; joint i moves about its z. -->
<robot name="ECM">
  <link name="base">
  </link>
  <link name="yaw">
    <visual>
      <origin xyz="0 0 0.22" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.029999999999999999" length="0.15999999999999998"/></geometry>
      <material name=""><color rgba="0.55 0.58 0.62 1"/></material>
    </visual>
  </link>
  <joint name="yaw_joint" type="revolute">
    <parent link="base"/>
    <child link="yaw"/>
    <origin xyz="0 0 0" rpy="0.78539816339744839 -1.5707963267948966 0.78539816339744828"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="100" velocity="1"/>
  </joint>
  <link name="pitch">
    <visual>
      <origin xyz="0.070000000000000007 0.22 0" rpy="0 -0 0"/>
      <geometry><box size="0.050000000000000003 0.29999999999999999 0.050000000000000003"/></geometry>
      <material name=""><color rgba="0.55 0.58 0.62 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.065000000000000002 0" rpy="-1.5707963267948963 0 0"/>
      <geometry><cylinder radius="0.0070000000000000001" length="0.049999999999999996"/></geometry>
      <material name=""><color rgba="0.15 0.15 0.17 1"/></material>
    </visual>
  </link>
  <joint name="pitch_joint" type="revolute">
    <parent link="yaw"/>
    <child link="pitch"/>
    <origin xyz="0 0 0" rpy="2.3561944901923448 -1.5707963267948968 2.3561944901923448"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.76800000000000002" upper="1.1339999999999999" effort="100" velocity="1"/>
  </joint>
  <link name="insertion">
    <visual>
      <origin xyz="0 0 -0.029999999999999999" rpy="0 -0 0"/>
      <geometry><box size="0.059999999999999998 0.059999999999999998 0.059999999999999998"/></geometry>
      <material name=""><color rgba="0.25 0.35 0.6 1"/></material>
    </visual>
  </link>
  <joint name="insertion_joint" type="prismatic">
    <parent link="pitch"/>
    <child link="insertion"/>
    <origin xyz="0 0.38219999999999998 -2.340300033170592e-17" rpy="1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.255" effort="100" velocity="1"/>
  </joint>
  <link name="roll">
    <visual>
      <origin xyz="0 0 -0.19445000000000001" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.0060000000000000001" length="0.37690000000000001"/></geometry>
      <material name=""><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 -0.41500000000000004" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.02" length="0.049999999999999989"/></geometry>
      <material name=""><color rgba="0.15 0.15 0.17 1"/></material>
    </visual>
  </link>
  <joint name="roll_joint" type="revolute">
    <parent link="insertion"/>
    <child link="roll"/>
    <origin xyz="0 0 0.38290000000000002" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.552" upper="1.552" effort="100" velocity="1"/>
  </joint>
  <link name="tool_tip">
  </link>
  <joint name="tool_tip" type="fixed">
    <parent link="roll"/>
    <child link="tool_tip"/>
    <origin xyz="0 0 0" rpy="3.1415926535897931 -3.1415926535897931 1.5707963267948966"/>
  </joint>
</robot>
