# metres and radians, map frame (docs/formats.md). The thesis' sink setup (FACTS.md section 3)
# with a full glass poured into an empty bowl.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: glass-1, type: glass, position: [1.40, 0.38]}
  - {name: bowl-1, type: bowl, position: [1.42, 0.62], fill: 0}
