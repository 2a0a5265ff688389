<?xml version="1.0"?>
<!-- DRACO-3-like humanoid, floating base, 27 joints (25 actuated + 2 passive proximal knees). Authored for the RPC-over-LCM project (issue 3). This URDF is the single source of truth.
     Primitive geometry; inertias diagonal in the link frame (principal axes = link axes), from the
     primitive of the <visual>; <collision> only on links that touch the world or other limbs
     (shortened so that neighbouring links do not overlap at the joints);
     fixed-joint child links without <inertial> are named frames. -->
<robot name="humanoid">
  <!-- Floating base. Root link: the free joint attaches here. -->
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="7"/>
      <inertia ixx="0.042" ixy="0" ixz="0" iyy="0.0198333333333" iyz="0" izz="0.0450333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.24 0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.24 0.12"/></geometry>
    </collision>
  </link>
  <!-- IMU frame (fixed to pelvis). -->
  <link name="imu">
  </link>
  <joint name="imu_fixed" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.09 -0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="60" velocity="10"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.8" effort="100" velocity="10"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.021475" ixy="0" ixz="0" iyy="0.021475" iyz="0" izz="0.00375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.8" effort="100" velocity="10"/>
  </joint>
  <!-- Rolling knee: the small link between the proximal and distal knee joints. -->
  <link name="l_knee_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00028" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00028"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </visual>
  </link>
  <!-- PASSIVE joint (effort limit 0): coupled 1:1 to l_knee_distal by the controller / simulator (rolling contact). Knee flexion = proximal + distal. -->
  <joint name="l_knee_proximal" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_knee_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="0" velocity="10"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0138666666667" ixy="0" ixz="0" iyy="0.0138666666667" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- Actuated distal knee joint. -->
  <joint name="l_knee_distal" type="revolute">
    <parent link="l_knee_link"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="150" velocity="10"/>
  </joint>
  <link name="l_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="60" velocity="10"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.00136" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.16 0.08 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.16 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="40" velocity="10"/>
  </joint>
  <!-- Sole centre (0.16 x 0.08 m contact surface). -->
  <link name="l_foot_contact">
  </link>
  <joint name="l_foot_contact_fixed" type="fixed">
    <parent link="l_foot"/>
    <child link="l_foot_contact"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.09 -0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="60" velocity="10"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.4" effort="100" velocity="10"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.021475" ixy="0" ixz="0" iyy="0.021475" iyz="0" izz="0.00375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.8" effort="100" velocity="10"/>
  </joint>
  <!-- Rolling knee: the small link between the proximal and distal knee joints. -->
  <link name="r_knee_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00028" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00028"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </visual>
  </link>
  <!-- PASSIVE joint (effort limit 0): coupled 1:1 to r_knee_distal by the controller / simulator (rolling contact). Knee flexion = proximal + distal. -->
  <joint name="r_knee_proximal" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_knee_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="0" velocity="10"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0138666666667" ixy="0" ixz="0" iyy="0.0138666666667" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- Actuated distal knee joint. -->
  <joint name="r_knee_distal" type="revolute">
    <parent link="r_knee_link"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="150" velocity="10"/>
  </joint>
  <link name="r_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="60" velocity="10"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.00136" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.16 0.08 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.16 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="40" velocity="10"/>
  </joint>
  <!-- Sole centre (0.16 x 0.08 m contact surface). -->
  <link name="r_foot_contact">
  </link>
  <joint name="r_foot_contact_fixed" type="fixed">
    <parent link="r_foot"/>
    <child link="r_foot_contact"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <!-- Torso is rigidly attached to the pelvis (no waist joint, as on DRACO 3). -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.1684" ixy="0" ixz="0" iyy="0.1156" iyz="0" izz="0.104"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.16 0.28 0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.16 0.28 0.3"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed" type="fixed">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00512" ixy="0" ixz="0" iyy="0.00512" iyz="0" izz="0.00512"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.32" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="6"/>
  </joint>
  <link name="l_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="l_shoulder_pitch_link"/>
    <origin xyz="0 0.18 0.26" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="8"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="2" effort="30" velocity="8"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00551458333333" ixy="0" ixz="0" iyy="0.00551458333333" iyz="0" izz="0.0006125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00340666666667" ixy="0" ixz="0" iyy="0.00340666666667" iyz="0" izz="0.00036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.22"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0" effort="20" velocity="8"/>
  </joint>
  <link name="l_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="7.2e-05" ixy="0" ixz="0" iyy="7.2e-05" iyz="0" izz="7.2e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </visual>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_forearm"/>
    <child link="l_wrist_yaw_link"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="10"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00029" ixy="0" ixz="0" iyy="0.00034" iyz="0" izz="0.00013"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.04 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.04 0.1"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_yaw_link"/>
    <child link="l_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="5" velocity="10"/>
  </joint>
  <!-- Hand contact / tool point (palm tip). -->
  <link name="l_hand_contact">
  </link>
  <joint name="l_hand_contact_fixed" type="fixed">
    <parent link="l_hand"/>
    <child link="l_hand_contact"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder_pitch_link"/>
    <origin xyz="0 -0.18 0.26" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="8"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000192" ixy="0" ixz="0" iyy="0.000192" iyz="0" izz="0.000192"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </visual>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="0.3" effort="30" velocity="8"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00551458333333" ixy="0" ixz="0" iyy="0.00551458333333" iyz="0" izz="0.0006125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00340666666667" ixy="0" ixz="0" iyy="0.00340666666667" iyz="0" izz="0.00036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.22"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="0" effort="20" velocity="8"/>
  </joint>
  <link name="r_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="7.2e-05" ixy="0" ixz="0" iyy="7.2e-05" iyz="0" izz="7.2e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </visual>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_forearm"/>
    <child link="r_wrist_yaw_link"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="10"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00029" ixy="0" ixz="0" iyy="0.00034" iyz="0" izz="0.00013"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.04 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.06 0.04 0.1"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_yaw_link"/>
    <child link="r_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="5" velocity="10"/>
  </joint>
  <!-- Hand contact / tool point (palm tip). -->
  <link name="r_hand_contact">
  </link>
  <joint name="r_hand_contact_fixed" type="fixed">
    <parent link="r_hand"/>
    <child link="r_hand_contact"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
</robot>
