<?xml version="1.0"?>
<!-- A mobile manipulator in the style of SayCan's: an omnidirectional base (its planar pose is
     the world-to-base_link transform, planned in SE(2)), a torso, a 7-DoF arm whose zero pose
     points straight up, and a parallel gripper. Collision geometry is primitive on purpose: it
     keeps a full-state check in the microseconds. Reach from the shoulder to the tool frame is
     0.35 + 0.32 + 0.18 = 0.85 m. -->
<robot name="saycan_robot">
  <link name="base_link">
    <collision name="chassis">
      <origin xyz="0 0 0.2"/>
      <geometry><box size="0.5 0.5 0.3"/></geometry>
    </collision>
  </link>

  <joint name="torso_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.35"/>
  </joint>
  <link name="torso_link">
    <collision name="column">
      <origin xyz="-0.04 0 0.3"/>
      <geometry><box size="0.3 0.3 0.6"/></geometry>
    </collision>
  </link>

  <joint name="arm_mount_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0.06 0 0.6"/>
  </joint>
  <link name="arm_base_link">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.07" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="arm_base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="1.4"/>
  </joint>
  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.2" effort="40" velocity="1.4"/>
  </joint>
  <link name="upper_arm_link">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
  </link>

  <joint name="upper_arm_roll_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="upper_arm_roll_link"/>
    <origin xyz="0 0 0.18"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="30" velocity="1.7"/>
  </joint>
  <link name="upper_arm_roll_link">
    <collision>
      <origin xyz="0 0 0.075"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_roll_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.17"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="1.7"/>
  </joint>
  <link name="forearm_link">
    <collision>
      <origin xyz="0 0 0.09"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="forearm_roll_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0 0 0.16"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="20" velocity="2.2"/>
  </joint>
  <link name="forearm_roll_link">
    <collision>
      <origin xyz="0 0 0.07"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.16"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2.3"/>
  </joint>
  <link name="wrist_link">
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>

  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_link"/>
    <child link="gripper_link"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="2.3"/>
  </joint>
  <link name="gripper_link">
    <collision name="palm">
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.05 0.14 0.05"/></geometry>
    </collision>
  </link>

  <!-- Fingers close towards each other along the palm <limit lower="0" upper="0.045" effort="20" velocity="0.1"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_finger_link">
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><box size="0.02 0.015 0.08"/><effort="20" velocity="0.1"/>
  </joint>
  <link name="left_finger_link">
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
     <collision name="palm">
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.05 0.14 0.05"/></geometry>
    </collision>
  </link>

  <!-- Fingers close towards each other along the palm <limit lower="0" upper="0.045" effort="20" velocity="0.1"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_finger_link">
    <collisik">
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><box size="0.02 0.015 0.08"/></geometry>
    </collision>
  </link>

  <!-- The tool frame sits between the fingertips; its z axis is the approach direction. -->
  <joint name="tool_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.12"/>
  </joint>
  <link name="tool_frame"/>
</robot>
