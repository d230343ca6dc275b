<?xml version="1.0"?>
<!-- The PR2 as cutpour models it: the kinematics of the public pr2_description (joint origins,
     axes and limits from shared/reference/FACTS.md section 1) with primitive collision shapes
     (boxes and cylinders of roughly the real link sizes) instead of meshes. Written for this
     project; docs/robot.md lists the choices. Units: metres, radians. -->
<robot name="pr2">
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
    <parent link="base_footprint"/><child link="base_link"/>
  </joint>
  <!-- the base: 0.668 x 0.668 m, top at about 0.33 m above the floor, plus the torso mast -->
  <link name="base_link">
    <collision><origin xyz="0 0 0.12" rpy="0 0 0"/><geometry><box size="0.668 0.668 0.26"/></geometry></collision>
    <collision><origin xyz="-0.12 0 0.52" rpy="0 0 0"/><geometry><box size="0.22 0.3 0.56"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <parent link="base_link"/><child link="torso_lift_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.33" effort="10000" velocity="0.013"/>
  </joint>
  <link name="torso_lift_link">
    <collision><origin xyz="-0.09 0 0.02" rpy="0 0 0"/><geometry><box size="0.2 0.26 0.3"/></geometry></collision>
  </link>

  <!-- head: pan and tilt, a plate and the camera; the optical frame looks along its z -->
  <joint name="head_pan_joint" type="revolute">
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <parent link="torso_lift_link"/><child link="head_pan_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" effort="6" velocity="6"/>
  </joint>
  <link name="head_pan_link">
    <collision><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <parent link="head_pan_link"/><child link="head_tilt_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4712" upper="1.3963" effort="100" velocity="5"/>
  </joint>
  <link name="head_tilt_link">
    <collision><origin xyz="0.0 0 0.02" rpy="0 0 0"/><geometry><box size="0.16 0.3 0.12"/></geometry></collision>
  </link>
  <joint name="head_plate_frame_joint" type="fixed">
    <origin xyz="0.0232 0 0.0645" rpy="0 0 0"/>
    <parent link="head_tilt_link"/><child link="head_plate_frame"/>
  </joint>
  <link name="head_plate_frame"/>
  <joint name="head_camera_joint" type="fixed">
    <origin xyz="0.045 0.06 0.0531" rpy="0 0 0"/>
    <parent link="head_plate_frame"/><child link="head_camera_link"/>
  </joint>
  <link name="head_camera_link"/>
  <joint name="head_camera_optical_joint" type="fixed">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
    <parent link="head_camera_link"/><child link="head_camera_optical_frame"/>
  </joint>
  <link name="head_camera_optical_frame"/>

  <!-- r arm: seven joints, shoulder pan axis at y = -0.188 from torso_lift_link -->
  <joint name="r_shoulder_pan_joint" type="revolute">
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <parent link="torso_lift_link"/><child link="r_shoulder_pan_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2853981634" upper="0.714601836603" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.24"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_pan_link"/><child link="r_shoulder_lift_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.07" length="0.14"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_lift_link"/><child link="r_upper_arm_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <link name="r_upper_arm_roll_link"/>
  <joint name="r_upper_arm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_upper_arm_roll_link"/><child link="r_upper_arm_link"/>
  </joint>
  <link name="r_upper_arm_link">
    <collision><origin xyz="0.22 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.065" length="0.28"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <parent link="r_upper_arm_link"/><child link="r_elbow_flex_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="r_elbow_flex_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.055" length="0.11"/></geometry></collision>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_elbow_flex_link"/><child link="r_forearm_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="r_forearm_roll_link"/>
  <joint name="r_forearm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_forearm_roll_link"/><child link="r_forearm_link"/>
  </joint>
  <link name="r_forearm_link">
    <collision><origin xyz="0.17 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <parent link="r_forearm_link"/><child link="r_wrist_flex_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_flex_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.035" length="0.07"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_wrist_flex_link"/><child link="r_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>
  <link name="r_wrist_roll_link"/>

  <!-- r gripper: palm at the wrist roll link, tool frame 0.18 m ahead, fingers opening along y -->
  <joint name="r_gripper_palm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_wrist_roll_link"/><child link="r_gripper_palm_link"/>
  </joint>
  <link name="r_gripper_palm_link">
    <collision><origin xyz="0.07 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></collision>
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <parent link="r_gripper_palm_link"/><child link="r_gripper_tool_frame"/>
  </joint>
  <link name="r_gripper_tool_frame"/>
  <!-- the opening between the finger pads, 0 .. 0.09 m; each finger moves half of it -->
  <joint name="r_gripper_joint" type="prismatic">
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <parent link="r_gripper_palm_link"/><child link="r_gripper_motor_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.09" effort="1000" velocity="0.2"/>
  </joint>
  <link name="r_gripper_motor_link"/>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <origin xyz="0.17 0.005 0" rpy="0 0 0"/>
    <parent link="r_gripper_palm_link"/><child link="r_gripper_l_finger_tip_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.1"/>
    <mimic joint="r_gripper_joint" multiplier="0.5" offset="0"/>
  </joint>
  <link name="r_gripper_l_finger_tip_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <origin xyz="0.17 -0.005 0" rpy="0 0 0"/>
    <parent link="r_gripper_palm_link"/><child link="r_gripper_r_finger_tip_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.1"/>
    <mimic joint="r_gripper_joint" multiplier="0.5" offset="0"/>
  </joint>
  <link name="r_gripper_r_finger_tip_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>

  <!-- l arm: seven joints, shoulder pan axis at y = 0.188 from torso_lift_link -->
  <joint name="l_shoulder_pan_joint" type="revolute">
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <parent link="torso_lift_link"/><child link="l_shoulder_pan_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.714601836603" upper="2.2853981634" effort="30" velocity="2.088"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.24"/></geometry></collision>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_pan_link"/><child link="l_shoulder_lift_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.07" length="0.14"/></geometry></collision>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_lift_link"/><child link="l_upper_arm_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>
  <link name="l_upper_arm_roll_link"/>
  <joint name="l_upper_arm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_upper_arm_roll_link"/><child link="l_upper_arm_link"/>
  </joint>
  <link name="l_upper_arm_link">
    <collision><origin xyz="0.22 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.065" length="0.28"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <parent link="l_upper_arm_link"/><child link="l_elbow_flex_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="l_elbow_flex_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.055" length="0.11"/></geometry></collision>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_elbow_flex_link"/><child link="l_forearm_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="l_forearm_roll_link"/>
  <joint name="l_forearm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_forearm_roll_link"/><child link="l_forearm_link"/>
  </joint>
  <link name="l_forearm_link">
    <collision><origin xyz="0.17 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <parent link="l_forearm_link"/><child link="l_wrist_flex_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="l_wrist_flex_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.035" length="0.07"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_wrist_flex_link"/><child link="l_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>
  <link name="l_wrist_roll_link"/>

  <!-- l gripper: palm at the wrist roll link, tool frame 0.18 m ahead, fingers opening along y -->
  <joint name="l_gripper_palm_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_wrist_roll_link"/><child link="l_gripper_palm_link"/>
  </joint>
  <link name="l_gripper_palm_link">
    <collision><origin xyz="0.07 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></collision>
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <parent link="l_gripper_palm_link"/><child link="l_gripper_tool_frame"/>
  </joint>
  <link name="l_gripper_tool_frame"/>
  <!-- the opening between the finger pads, 0 .. 0.09 m; each finger moves half of it -->
  <joint name="l_gripper_joint" type="prismatic">
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <parent link="l_gripper_palm_link"/><child link="l_gripper_motor_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.09" effort="1000" velocity="0.2"/>
  </joint>
  <link name="l_gripper_motor_link"/>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <origin xyz="0.17 0.005 0" rpy="0 0 0"/>
    <parent link="l_gripper_palm_link"/><child link="l_gripper_l_finger_tip_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.1"/>
    <mimic joint="l_gripper_joint" multiplier="0.5" offset="0"/>
  </joint>
  <link name="l_gripper_l_finger_tip_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <origin xyz="0.17 -0.005 0" rpy="0 0 0"/>
    <parent link="l_gripper_palm_link"/><child link="l_gripper_r_finger_tip_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.1"/>
    <mimic joint="l_gripper_joint" multiplier="0.5" offset="0"/>
  </joint>
  <link name="l_gripper_r_finger_tip_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.01 0.02"/></geometry></collision>
  </link>
</robot>
