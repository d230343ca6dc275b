# metres and radians, map frame (docs/formats.md). The thesis' sink setup (FACTS.md section 3)
# with a 1 l pitcher, 470 ml in it (0.25 of its cavity), poured into an empty mug: the pitcher is
# wider than the gripper opens and is taken by its handle (on its -y side, toward the robot's
# right), and it pours by its spout (on its +y side), turned toward the mug.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: pitcher-1, type: pitcher, position: [1.40, 0.36], fill: 0.25}
  - {name: mug-1, type: mug, position: [1.42, 0.66], fill: 0}
