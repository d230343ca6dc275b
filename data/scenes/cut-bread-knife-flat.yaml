# metres and radians, map frame (docs/formats.md). The bread on its board at the sink, the knife
# lying flat on the counter where someone left it, turned 45 degrees, nothing under its handle:
# the robot takes it up with a pinch from above, lays it with its handle over the counter's
# front edge, cuts, and lays it back where it lay (docs/plans.md, "The knife laid at an edge").
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: 1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.45, 0.12], yaw: 0.7853982}
