# metres and radians, map frame (docs/formats.md). The thesis' sink setup (FACTS.md section 3)
# with a tomato on the cutting board, the small knife on the board, its handle over the board's
# front edge: the tomato is quartered (halved, then each half where it comes to rest).
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}
  - {name: tomato-1, type: tomato, position: [1.50, 0.62]}
  - {name: knife-1, type: knife, position: [1.39, 0.48, 0.878], yaw: 0.0}
