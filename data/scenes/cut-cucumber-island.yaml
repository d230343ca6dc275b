# metres and radians, map frame (docs/formats.md). The island setup of the weisswurst
# (scenes/cut-weisswurst-island.yaml) with a cucumber on the board.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [-0.87, 0.90], yaw: 1.5707963}
  - {name: cucumber-1, type: cucumber, position: [-0.87, 0.88], yaw: 1.5707963}
  - {name: knife-1, type: knife, position: [-0.76, 1.02, 0.879], yaw: 3.1415927}
