# metres and radians, map frame (docs/formats.md). Thesis setup (FACTS.md section 3), with the
# food on a cutting board and the knife lying on the board, its handle over the board's front
# edge so that the hand can take it with the blade upright (docs/plans.md, "Cutting").
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.909], yaw: -1.5707963}
  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}
