# Two pours into one cup in one world (docs/tasks.md): the left arm pours cup-1 into cup-2 and
# puts it back, then the right arm pours the bottle into the same cup until it is 90 % full.
scene: ../scenes/pour-island.yaml
steps:
  - (an action (type pouring) (source (an object (name cup-1))) (object (an object (name cup-2))) (arm left))
  - (an action (type pouring) (source (an object (name bottle-1))) (object (an object (name cup-2))) (arm right))
