# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
# The knife lies along y (yaw pi/2) so that the sausage does not fall onto it.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: weisswurst-1, type: weisswurst, position: [1.40, 0.60, 0.90], yaw: -1.5707963}
  - {name: knife-1, type: knife, position: [1.50, 0.60], yaw: 1.5707963}
