# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
# FACTS lists the knife at the sausage's own position (-0.95, 0.90); here it lies beside the
# sausage on the robot's right, along y, within reach of a hand coming from above (0.75 m
# ahead of the base, which the island's edge keeps at x >= -0.34, is beyond it).
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: weisswurst-1, type: weisswurst, position: [-0.95, 0.90, 0.90], yaw: 1.5707963}
  - {name: knife-1, type: knife, position: [-0.82, 1.14], yaw: 1.5707963}
