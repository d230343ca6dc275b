# Across the kitchen in one world (docs/tasks.md): take the cup from the sink counter, carry it
# to the kitchen island (the base drives around the island's end if it must) and pour it into
# the cup there.
scene: ../scenes/across-the-kitchen.yaml
steps:
  - (an action (type picking-up) (object (an object (name cup-1))))
  - (an action (type pouring) (source (an object (name cup-1))) (object (an object (name cup-2))))
