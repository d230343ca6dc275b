# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
# FACTS lists the knife at (1.50, 0.60), right behind the sausage; here it lies beside it on
# the robot's right, along y, where it is neither hidden nor out of reach from above.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: weisswurst-1, type: weisswurst, position: [1.40, 0.60, 0.90], yaw: -1.5707963}
  - {name: knife-1, type: knife, position: [1.38, 0.36], yaw: 1.5707963}
