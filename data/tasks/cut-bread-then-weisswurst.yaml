# The thesis' cutting demo as one task (chapter 6): cut the bread, then the weisswurst, in one
# world; the robot moves between the two boards (docs/tasks.md).
scene: ../scenes/cut-both-island.yaml
steps:
  - (an action (type cutting) (object (an object (type bread))))
  - (an action (type cutting) (object (an object (type weisswurst))))
