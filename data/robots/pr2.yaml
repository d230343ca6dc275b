# What cutpour needs to know about the PR2 beyond its URDF (docs/robot.md), like an SRDF:
# which joints and frames make up each arm, the torso and head joints, named postures and the
# start state. Joint limits and the grippers' widest opening come from the URDF itself.
urdf: pr2.urdf
# Which tool orientations each arm's IK reaches where (docs/robot.md); regenerate it with
# `cutpour reachability --out data/robots/pr2-reachability.txt` when the arms change.
reachability: pr2-reachability.txt
torso-joint: torso_lift_joint
head:
  pan-joint: head_pan_joint
  tilt-joint: head_tilt_joint
  camera-frame: head_camera_optical_frame
arms:
  left:
    tool-frame: l_gripper_tool_frame
    gripper-joint: l_gripper_joint
    palm-link: l_gripper_palm_link
  right:
    tool-frame: r_gripper_tool_frame
    gripper-joint: r_gripper_joint
    palm-link: r_gripper_palm_link
postures:
  # Arms beside the body, forearms up (the PR2's usual park pose).
  park:
    r_shoulder_pan_joint: -1.7126
    r_shoulder_lift_joint: -0.2567
    r_upper_arm_roll_joint: -1.4634
    r_elbow_flex_joint: -2.1222
    r_forearm_roll_joint: 1.7663
    r_wrist_flex_joint: -0.0794
    r_wrist_roll_joint: 0.0511
    l_shoulder_pan_joint: 1.9653
    l_shoulder_lift_joint: -0.2650
    l_upper_arm_roll_joint: 1.3838
    l_elbow_flex_joint: -2.1225
    l_forearm_roll_joint: -1.8531
    l_wrist_flex_joint: -0.0735
    l_wrist_roll_joint: 0.0
# Where a scene without a robot entry starts: the thesis demo's sink pose.
start:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
  posture: park
