<?xml version="1.0"?>
<!-- PSM: written by rigidcal (sim/urdf_arm.cc, ArmUrdf) from the modified-DH table of
     kinematics/dvrk_kinematics.cc (../shared/facts.md). Do not edit: regenerate with
     rigidcal_write_models. Link i's frame is DH frame i; joint i moves about its z. -->
<robot name="PSM">
  <link name="base">
  </link>
  <link name="outer_yaw">
    <visual>
      <origin xyz="0 0 0.22" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.029999999999999999" length="0.15999999999999998"/></geometry>
      <material name=""><color rgba="0.55 0.58 0.62 1"/></material>
    </visual>
  </link>
  <joint name="outer_yaw_joint" type="revolute">
    <parent link="base"/>
    <child link="outer_yaw"/>
    <origin xyz="0 0 0" rpy="0.78539816339744839 -1.5707963267948966 0.78539816339744828"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5880000000000001" upper="1.5880000000000001" effort="100" velocity="1"/>
  </joint>
  <link name="outer_pitch">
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
  <joint name="outer_pitch_joint" type="revolute">
    <parent link="outer_yaw"/>
    <child link="outer_pitch"/>
    <origin xyz="0 0 0" rpy="2.3561944901923448 -1.5707963267948968 2.3561944901923448"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.92500000000000004" upper="0.92500000000000004" effort="100" velocity="1"/>
  </joint>
  <link name="outer_insertion">
    <visual>
      <origin xyz="0 0 -0.029999999999999999" rpy="0 -0 0"/>
      <geometry><box size="0.059999999999999998 0.059999999999999998 0.059999999999999998"/></geometry>
      <material name=""><color rgba="0.25 0.35 0.6 1"/></material>
    </visual>
  </link>
  <joint name="outer_insertion_joint" type="prismatic">
    <parent link="outer_pitch"/>
    <child link="outer_insertion"/>
    <origin xyz="0 0.43180000000000002 -2.6440124393591356e-17" rpy="1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.23999999999999999" effort="100" velocity="1"/>
  </joint>
  <link name="outer_roll">
    <visual>
      <origin xyz="0 0 -0.21010000000000001" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.0041999999999999997" length="0.41220000000000001"/></geometry>
      <material name=""><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="outer_roll_joint" type="revolute">
    <parent link="outer_insertion"/>
    <child link="outer_roll"/>
    <origin xyz="0 0 0.41620000000000001" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.5380000000000003" upper="4.5380000000000003" effort="100" velocity="1"/>
  </joint>
  <link name="outer_wrist_pitch">
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.0030000000000000001" length="0.0060000000000000001"/></geometry>
      <material name=""><color rgba="0.15 0.15 0.17 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0045500000000000002 0 0" rpy="0 1.5707963267948963 0"/>
      <geometry><cylinder radius="0.0025000000000000001" length="0.0091000000000000004"/></geometry>
      <material name=""><color rgba="0.15 0.15 0.17 1"/></material>
    </visual>
  </link>
  <joint name="outer_wrist_pitch_joint" type="revolute">
    <parent link="outer_roll"/>
    <child link="outer_wrist_pitch"/>
    <origin xyz="0 0 0" rpy="2.3561944901923448 -1.5707963267948968 2.3561944901923448"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3959999999999999" upper="1.3959999999999999" effort="100" velocity="1"/>
  </joint>
  <link name="outer_wrist_yaw">
    <visual>
      <origin xyz="-0 -0.0067499999999999999 -0" rpy="-1.5707963267948963 0 0"/>
      <geometry><cylinder radius="0.002" length="0.0065000000000000006"/></geometry>
      <material name=""><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="outer_wrist_yaw_joint" type="revolute">
    <parent link="outer_wrist_pitch"/>
    <child link="outer_wrist_yaw"/>
    <origin xyz="0.0091000000000000004 0 0" rpy="2.3561944901923448 -1.5707963267948968 2.3561944901923448"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3959999999999999" upper="1.3959999999999999" effort="100" velocity="1"/>
  </joint>
  <link name="tool_tip">
  </link>
  <joint name="tool_tip" type="fixed">
    <parent link="outer_wrist_yaw"/>
    <child link="tool_tip"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
</robot>
