# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
# FACTS lists the knife at the sausage's own position (-0.95, 0.90); it lies 0.10 m further
# from the robot here, along y, so that the two do not overlap.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: weisswurst-1, type: weisswurst, position: [-0.95, 0.90, 0.90], yaw: 1.5707963}
  - {name: knife-1, type: knife, position: [-1.05, 0.90], yaw: 1.5707963}
