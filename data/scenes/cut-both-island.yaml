# metres and radians, map frame (docs/formats.md). Two cutting setups of the thesis side by side
# on the kitchen island (FACTS.md section 3): the bread with the big knife on board-1, the
# weisswurst with the small knife on board-2, for data/tasks/cut-bread-then-weisswurst.yaml.
robot:
  base: {x: -0.30, y: 0.90, yaw: 3.1415927}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [-0.87, 0.90], yaw: 1.5707963}
  - {name: bread-1, type: bread, position: [-0.87, 0.86, 0.910], yaw: 1.5707963}
  - {name: big-knife-1, type: big-knife, position: [-0.83, 1.05, 0.878], yaw: 3.1415927}
  - {name: board-2, type: cutting-board, position: [-0.87, 1.45], yaw: 1.5707963}
  - {name: weisswurst-1, type: weisswurst, position: [-0.87, 1.43, 0.893], yaw: 1.5707963}
  - {name: knife-1, type: knife, position: [-0.76, 1.57, 0.879], yaw: 3.1415927}
