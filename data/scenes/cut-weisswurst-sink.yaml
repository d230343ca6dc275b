# metres and radians, map frame (docs/formats.md). Thesis setup (FACTS.md section 3), with the
# food on a cutting board and the knife lying on the board, its handle over the board's front
# edge so that the hand can take it with the blade upright (docs/plans.md, "Cutting").
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: weisswurst-1, type: weisswurst, position: [1.50, 0.62, 0.892], yaw: -1.5707963}
  - {name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}
