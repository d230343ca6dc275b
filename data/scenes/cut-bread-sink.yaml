# metres and radians, map frame (docs/formats.md). Thesis setup, FACTS.md section 3.
# Bread long side across the robot's view (object y away from the robot). FACTS lists the big
# knife at (1.50, 0.60), right behind the bread as seen from the robot (hidden by it); it lies
# 0.30 m to the side here, as in the island setup.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: bread-1, type: bread, position: [1.40, 0.60, 0.95], yaw: -1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.50, 0.90], yaw: 1.5707963}
