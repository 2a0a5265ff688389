<?xml version="1.0"?>
<!-- A 4-DoF arm for the `rpc robot new` test (tests/robot_new): fixed pedestal, yaw, three
     pitch joints (the elbow limited to [0.1, 2.6], so zero is outside), a fixed tool point. -->
<robot name="arm4_test">
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0084" ixy="0" ixz="0" iyy="0.0084" iyz="0" izz="0.0072"/>
    </inertial>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="turret">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0016075" ixy="0" ixz="0" iyy="0.0016075" iyz="0" izz="0.001215"/>
    </inertial>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0117094" ixy="0" ixz="0" iyy="0.0117094" iyz="0" izz="0.00091875"/>
    </inertial>
    <collision><origin xyz="0 0 0.15" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.3"/></geometry></collision>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00489" ixy="0" ixz="0" iyy="0.00489" iyz="0" izz="0.000405"/>
    </inertial>
    <collision><origin xyz="0 0 0.125" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.25"/></geometry></collision>
  </link>
  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000275833" ixy="0" ixz="0" iyy="0.000275833" iyz="0" izz="0.000125"/>
    </inertial>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.08"/></geometry></collision>
  </link>
  <joint name="yaw" type="revolute">
    <parent link="pedestal"/><child link="turret"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="40" velocity="3"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="60" velocity="3"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.30" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.1" upper="2.6" effort="30" velocity="3"/>
  </joint>
  <joint name="wrist_pitch" type="revolute">
    <parent link="fore"/><child link="wrist"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="3"/>
  </joint>
  <joint name="tool_fix" type="fixed">
    <parent link="wrist"/><child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
