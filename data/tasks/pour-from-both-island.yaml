# The thesis' pouring chain (chapter 6): pick up cup-1 with the left arm and the bottle with the
# right, then pour from each into cup-2, in one world (docs/tasks.md). Both stay in the hands.
scene: ../scenes/pour-island.yaml
steps:
  - (an action (type picking-up) (object (an object (name cup-1))) (arm left))
  - (an action (type picking-up) (object (an object (name bottle-1))) (arm right))
  - (an action (type pouring) (source (an object (name cup-1))) (object (an object (name cup-2))) (arm left))
  - (an action (type pouring) (source (an object (name bottle-1))) (object (an object (name cup-2))) (arm right))
