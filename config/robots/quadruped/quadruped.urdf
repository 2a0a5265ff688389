<?xml version="1.0"?>
<!-- Mini-Cheetah-scale quadruped, floating base, 12 joints. Authored for the RPC-over-LCM project (issue 3). This URDF is the single source of truth.
     Primitive geometry; inertias diagonal in the link frame (principal axes = link axes), from the
     primitive of the <visual>; <collision> only on links that touch the world or other limbs
     (shortened so that neighbouring links do not overlap at the joints);
     fixed-joint child links without <inertial> are named frames. -->
<robot name="quadruped">
  <!-- Floating base. Root link: the free joint attaches here. -->
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.3"/>
      <inertia ixx="0.0126775" ixy="0" ixz="0" iyy="0.04246" iyz="0" izz="0.0496375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.38 0.19 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.38 0.19 0.1"/></geometry>
    </collision>
  </link>
  <!-- IMU frame (fixed to trunk). -->
  <link name="imu">
  </link>
  <joint name="imu_fixed" type="fixed">
    <parent link="trunk"/>
    <child link="imu"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="fl_abd_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00054675" ixy="0" ixz="0" iyy="0.000435375" iyz="0" izz="0.000435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="fl_hip_abd" type="revolute">
    <parent link="trunk"/>
    <child link="fl_abd_link"/>
    <origin xyz="0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="18" velocity="40"/>
  </joint>
  <link name="fl_thigh">
    <inertial>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00235536283333" ixy="0" ixz="0" iyy="0.00237253366667" iyz="0" izz="0.000112270833333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.035 0.03 0.209"/></geometry>
    </visual>
  </link>
  <joint name="fl_hip_flex" type="revolute">
    <parent link="fl_abd_link"/>
    <child link="fl_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="3" effort="18" velocity="40"/>
  </joint>
  <link name="fl_shank">
    <inertial>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004803125" ixy="0" ixz="0" iyy="0.0004803125" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.195"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="fl_knee" type="revolute">
    <parent link="fl_thigh"/>
    <child link="fl_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.7" upper="-0.5" effort="28" velocity="26"/>
  </joint>
  <!-- Point foot (contact point). -->
  <link name="fl_foot">
  </link>
  <joint name="fl_foot_fixed" type="fixed">
    <parent link="fl_shank"/>
    <child link="fl_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="fr_abd_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00054675" ixy="0" ixz="0" iyy="0.000435375" iyz="0" izz="0.000435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="fr_hip_abd" type="revolute">
    <parent link="trunk"/>
    <child link="fr_abd_link"/>
    <origin xyz="0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="18" velocity="40"/>
  </joint>
  <link name="fr_thigh">
    <inertial>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00235536283333" ixy="0" ixz="0" iyy="0.00237253366667" iyz="0" izz="0.000112270833333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.035 0.03 0.209"/></geometry>
    </visual>
  </link>
  <joint name="fr_hip_flex" type="revolute">
    <parent link="fr_abd_link"/>
    <child link="fr_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="3" effort="18" velocity="40"/>
  </joint>
  <link name="fr_shank">
    <inertial>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004803125" ixy="0" ixz="0" iyy="0.0004803125" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.195"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="fr_knee" type="revolute">
    <parent link="fr_thigh"/>
    <child link="fr_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.7" upper="-0.5" effort="28" velocity="26"/>
  </joint>
  <!-- Point foot (contact point). -->
  <link name="fr_foot">
  </link>
  <joint name="fr_foot_fixed" type="fixed">
    <parent link="fr_shank"/>
    <child link="fr_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="hl_abd_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00054675" ixy="0" ixz="0" iyy="0.000435375" iyz="0" izz="0.000435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="hl_hip_abd" type="revolute">
    <parent link="trunk"/>
    <child link="hl_abd_link"/>
    <origin xyz="-0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="18" velocity="40"/>
  </joint>
  <link name="hl_thigh">
    <inertial>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00235536283333" ixy="0" ixz="0" iyy="0.00237253366667" iyz="0" izz="0.000112270833333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.035 0.03 0.209"/></geometry>
    </visual>
  </link>
  <joint name="hl_hip_flex" type="revolute">
    <parent link="hl_abd_link"/>
    <child link="hl_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="3" effort="18" velocity="40"/>
  </joint>
  <link name="hl_shank">
    <inertial>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004803125" ixy="0" ixz="0" iyy="0.0004803125" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.195"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="hl_knee" type="revolute">
    <parent link="hl_thigh"/>
    <child link="hl_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.7" upper="-0.5" effort="28" velocity="26"/>
  </joint>
  <!-- Point foot (contact point). -->
  <link name="hl_foot">
  </link>
  <joint name="hl_foot_fixed" type="fixed">
    <parent link="hl_shank"/>
    <child link="hl_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="hr_abd_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00054675" ixy="0" ixz="0" iyy="0.000435375" iyz="0" izz="0.000435375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="hr_hip_abd" type="revolute">
    <parent link="trunk"/>
    <child link="hr_abd_link"/>
    <origin xyz="-0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="18" velocity="40"/>
  </joint>
  <link name="hr_thigh">
    <inertial>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00235536283333" ixy="0" ixz="0" iyy="0.00237253366667" iyz="0" izz="0.000112270833333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.035 0.03 0.209"/></geometry>
    </visual>
  </link>
  <joint name="hr_hip_flex" type="revolute">
    <parent link="hr_abd_link"/>
    <child link="hr_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="3" effort="18" velocity="40"/>
  </joint>
  <link name="hr_shank">
    <inertial>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004803125" ixy="0" ixz="0" iyy="0.0004803125" iyz="0" izz="1e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0975" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.195"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.195" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="hr_knee" type="revolute">
    <parent link="hr_thigh"/>
    <child link="hr_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.7" upper="-0.5" effort="28" velocity="26"/>
  </joint>
  <!-- Point foot (contact point). -->
  <link name="hr_foot">
  </link>
  <joint name="hr_foot_fixed" type="fixed">
    <parent link="hr_shank"/>
    <child link="hr_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
</robot>
