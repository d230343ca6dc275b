# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: bread-1, type: bread, position: [-0.85, 0.90, 0.95], yaw: 1.5707963}
  - {name: big-knife-1, type: big-knife, position: [-0.95, 1.20], yaw: 1.5707963}
