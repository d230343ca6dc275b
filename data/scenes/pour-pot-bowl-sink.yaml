# metres and radians, map frame (docs/formats.md). The thesis' sink setup (FACTS.md section 3)
# with a 20 cm pot, 400 ml in it (0.1 of its cavity), poured into an empty bowl with both
# hands: the pot stands with its handles to the robot's left and right and its pouring lip
# away from the robot, the bowl beyond it to the right.
robot:
  base: {x: 0.73, y: 0.60, yaw: 0.0}
  torso: 0.3
objects:
  - {name: pot-1, type: pot, position: [1.40, 0.80], fill: 0.1}
  - {name: bowl-1, type: bowl, position: [1.60, 0.45], fill: 0}
