# metres and radians, map frame (docs/formats.md). A cup of water on the sink counter and an
# empty cup on the kitchen island, 2.3 m apart across the kitchen; the robot at the sink.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: cup-1, type: cup, position: [1.40, 0.40]}
  - {name: cup-2, type: cup, position: [-0.85, 0.90], fill: 0}
