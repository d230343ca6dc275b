# metres and radians, map frame (docs/formats.md). The bread on its board at the sink, the big
# knife standing in its block to the right of the board: the robot draws it out of its slot with
# a pinch from above the block's front, lays it with its handle over the counter's front edge,
# cuts, and puts it back into its slot (docs/plans.md, "A knife block").
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: 1.5707963}
  - {name: knife-block-1, type: knife-block, position: [1.45, 0.15]}
  - {name: big-knife-1, type: big-knife, in: knife-block-1}
