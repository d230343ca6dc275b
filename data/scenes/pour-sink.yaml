# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [1.40, 0.40]}
  - {name: cup-2, type: cup, position: [1.40, 0.60], yaw: 1.5707963, fill: 0}
  - {name: bottle-1, type: bottle, position: [1.40, 0.80]}
