<?xml version="1.0"?>
<!-- A small quadruped for the `rpc robot new` test (tests/robot_new): ANYmal-like names,
     knees pointing backward, +y pitch axes; not config/robots/quadruped. Hand-written numbers:
     body 0.46 x 0.24 x 0.11 m 5.5 kg, hip 0.45 kg, thigh 0.23 m 0.8 kg, shank 0.21 m 0.22 kg,
     toe sphere r 0.022 m 0.04 kg lidar 0.3 kg (total 11.84 kg). -->
<robot name="dog_test">
  <link name="chassis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.5"/>
      <inertia ixx="0.0319458" ixy="0" ixz="0" iyy="0.102529" iyz="0" izz="0.123383"/>
    </inertial>
    <collision><geometry><box size="0.46 0.24 0.11"/></geometry></collision>
  </link>
  <joint name="lidar_mount" type="fixed">
    <parent link="chassis"/><child link="lidar"/>
    <origin xyz="0.15 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000154375" ixy="0" ixz="0" iyy="0.000154375" iyz="0" izz="0.00018375"/>
    </inertial>
    <collision><geometry><cylinder radius="0.035" length="0.05"/></geometry></collision>
  </link>
  <joint name="lf_haa" type="revolute">
    <parent link="chassis"/><child link="lf_hip"/>
    <origin xyz="0.19 0.085 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="25" velocity="20"/>
  </joint>
  <link name="lf_hip">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036375" iyz="0" izz="0.00036375"/>
    </inertial>
    <collision><origin xyz="0 0.02 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="lf_hfe" type="revolute">
    <parent link="lf_hip"/><child link="lf_thigh"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="25" velocity="20"/>
  </joint>
  <link name="lf_thigh">
    <inertial>
      <origin xyz="0 0 -0.115" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00365167" ixy="0" ixz="0" iyy="0.00365167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><origin xyz="0 0 -0.115" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.17"/></geometry></collision>
  </link>
  <joint name="lf_kfe" type="revolute">
    <parent link="lf_thigh"/><child link="lf_shank"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.0" effort="35" velocity="20"/>
  </joint>
  <link name="lf_shank">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000820875" ixy="0" ixz="0" iyy="0.000820875" iyz="0" izz="2.475e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.13"/></geometry></collision>
  </link>
  <joint name="lf_toe_fix" type="fixed">
    <parent link="lf_shank"/><child link="lf_toe"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
  </joint>
  <link name="lf_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.744e-06" ixy="0" ixz="0" iyy="7.744e-06" iyz="0" izz="7.744e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="rf_haa" type="revolute">
    <parent link="chassis"/><child link="rf_hip"/>
    <origin xyz="0.19 -0.085 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="25" velocity="20"/>
  </joint>
  <link name="rf_hip">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036375" iyz="0" izz="0.00036375"/>
    </inertial>
    <collision><origin xyz="0 -0.02 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="rf_hfe" type="revolute">
    <parent link="rf_hip"/><child link="rf_thigh"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="25" velocity="20"/>
  </joint>
  <link name="rf_thigh">
    <inertial>
      <origin xyz="0 0 -0.115" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00365167" ixy="0" ixz="0" iyy="0.00365167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><origin xyz="0 0 -0.115" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.17"/></geometry></collision>
  </link>
  <joint name="rf_kfe" type="revolute">
    <parent link="rf_thigh"/><child link="rf_shank"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.0" effort="35" velocity="20"/>
  </joint>
  <link name="rf_shank">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000820875" ixy="0" ixz="0" iyy="0.000820875" iyz="0" izz="2.475e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.13"/></geometry></collision>
  </link>
  <joint name="rf_toe_fix" type="fixed">
    <parent link="rf_shank"/><child link="rf_toe"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
  </joint>
  <link name="rf_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.744e-06" ixy="0" ixz="0" iyy="7.744e-06" iyz="0" izz="7.744e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="lh_haa" type="revolute">
    <parent link="chassis"/><child link="lh_hip"/>
    <origin xyz="-0.19 0.085 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="25" velocity="20"/>
  </joint>
  <link name="lh_hip">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036375" iyz="0" izz="0.00036375"/>
    </inertial>
    <collision><origin xyz="0 0.02 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="lh_hfe" type="revolute">
    <parent link="lh_hip"/><child link="lh_thigh"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="25" velocity="20"/>
  </joint>
  <link name="lh_thigh">
    <inertial>
      <origin xyz="0 0 -0.115" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00365167" ixy="0" ixz="0" iyy="0.00365167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><origin xyz="0 0 -0.115" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.17"/></geometry></collision>
  </link>
  <joint name="lh_kfe" type="revolute">
    <parent link="lh_thigh"/><child link="lh_shank"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.0" effort="35" velocity="20"/>
  </joint>
  <link name="lh_shank">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000820875" ixy="0" ixz="0" iyy="0.000820875" iyz="0" izz="2.475e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.13"/></geometry></collision>
  </link>
  <joint name="lh_toe_fix" type="fixed">
    <parent link="lh_shank"/><child link="lh_toe"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
  </joint>
  <link name="lh_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.744e-06" ixy="0" ixz="0" iyy="7.744e-06" iyz="0" izz="7.744e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <joint name="rh_haa" type="revolute">
    <parent link="chassis"/><child link="rh_hip"/>
    <origin xyz="-0.19 -0.085 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="25" velocity="20"/>
  </joint>
  <link name="rh_hip">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036375" iyz="0" izz="0.00036375"/>
    </inertial>
    <collision><origin xyz="0 -0.02 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.07"/></geometry></collision>
  </link>
  <joint name="rh_hfe" type="revolute">
    <parent link="rh_hip"/><child link="rh_thigh"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="25" velocity="20"/>
  </joint>
  <link name="rh_thigh">
    <inertial>
      <origin xyz="0 0 -0.115" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00365167" ixy="0" ixz="0" iyy="0.00365167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><origin xyz="0 0 -0.115" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.17"/></geometry></collision>
  </link>
  <joint name="rh_kfe" type="revolute">
    <parent link="rh_thigh"/><child link="rh_shank"/>
    <origin xyz="0 0 -0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.0" effort="35" velocity="20"/>
  </joint>
  <link name="rh_shank">
    <inertial>
      <origin xyz="0 0 -0.105" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000820875" ixy="0" ixz="0" iyy="0.000820875" iyz="0" izz="2.475e-05"/>
    </inertial>
    <collision><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.13"/></geometry></collision>
  </link>
  <joint name="rh_toe_fix" type="fixed">
    <parent link="rh_shank"/><child link="rh_toe"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
  </joint>
  <link name="rh_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.744e-06" ixy="0" ixz="0" iyy="7.744e-06" iyz="0" izz="7.744e-06"/>
    </inertial>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
</robot>
