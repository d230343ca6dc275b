# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [-0.85, 0.60]}
  - {name: cup-2, type: cup, position: [-0.85, 0.90], fill: 0}
  - {name: bottle-1, type: bottle, position: [-0.85, 1.10]}
