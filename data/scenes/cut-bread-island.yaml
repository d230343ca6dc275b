# metres and radians, map frame (docs/formats.md). Thesis setup (FACTS.md section 3), with the
# food on a cutting board and the knife lying on the board, its handle over the board's front
# edge so that the hand can take it with the blade upright (docs/plans.md, "Cutting").
# As at the sink, turned to face -x: the board 0.20 m in from the island's edge (x = -0.67),
# the knife taken within 6 cm of the island's edge (the palm, 6 cm behind the fingers and
# reaching lower than the handle, stays in front of it). The robot backs off 0.1 m to reach it.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [-0.87, 0.90], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [-0.87, 0.86, 0.910], yaw: 1.5707963}
  - {name: big-knife-1, type: big-knife, position: [-0.83, 1.05, 0.878], yaw: 3.1415927}
