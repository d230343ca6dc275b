# Location designators in one world (docs/designators.md, docs/tasks.md): go where the robot
# reaches cup-1 on the sink counter, take it up, put it down on the kitchen island beside cup-2
# (the robot drives there), then go where the camera sees it and find the cups within reach.
scene: ../scenes/across-the-kitchen.yaml
steps:
  - (an action (type navigating) (location (a location (reachable-for pr2) (object (an object (name cup-1))))))
  - (an action (type picking-up) (object (an object (name cup-1))))
  - (an action (type placing) (object (an object (name cup-1))) (location (a location (on (an object (name kitchen-island))) (near (an object (name cup-2))))))
  - (an action (type navigating) (location (a location (visible-for pr2) (object (an object (name cup-1))))))
  - (an action (type detecting) (object (an object (type cup) (location (a location (reachable-for pr2))))))
