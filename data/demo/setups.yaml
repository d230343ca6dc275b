# The demo's 30 setups: the twelve configurations of the thesis' chapter 6 extended (the
# first 24), then the new foods and containers: an apple halved, a tomato quartered, a cucumber
# sliced, a glass poured into a bowl, the pot poured into a bowl with both hands and the pitcher into a mug
# (docs/results.md). Scenes are relative to the data directory. Cutting names the knife's
# arm; pouring leaves the arm to the reasoning.
setups:
  - name: cut-bread-island-right
    location: island
    scene: scenes/cut-bread-island.yaml
    designator: (an action (type cutting) (object (an object (type bread))) (arm right))
  - name: cut-bread-island-left
    location: island
    scene: scenes/cut-bread-island.yaml
    designator: (an action (type cutting) (object (an object (type bread))) (arm left))
  - name: cut-bread-sink-right
    location: sink
    scene: scenes/cut-bread-sink.yaml
    designator: (an action (type cutting) (object (an object (type bread))) (arm right))
  - name: cut-bread-sink-left
    location: sink
    scene: scenes/cut-bread-sink.yaml
    designator: (an action (type cutting) (object (an object (type bread))) (arm left))
  - name: cut-weisswurst-island-right
    location: island
    scene: scenes/cut-weisswurst-island.yaml
    designator: (an action (type cutting) (object (an object (type weisswurst))) (arm right))
  - name: cut-weisswurst-island-left
    location: island
    scene: scenes/cut-weisswurst-island.yaml
    designator: (an action (type cutting) (object (an object (type weisswurst))) (arm left))
  - name: cut-weisswurst-sink-right
    location: sink
    scene: scenes/cut-weisswurst-sink.yaml
    designator: (an action (type cutting) (object (an object (type weisswurst))) (arm right))
  - name: cut-weisswurst-sink-left
    location: sink
    scene: scenes/cut-weisswurst-sink.yaml
    designator: (an action (type cutting) (object (an object (type weisswurst))) (arm left))
  - name: pour-cup-island-front
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side front))
  - name: pour-cup-island-back
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side back))
  - name: pour-cup-island-left
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side left))
  - name: pour-cup-island-right
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side right))
  - name: pour-cup-sink-front
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side front))
  - name: pour-cup-sink-back
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side back))
  - name: pour-cup-sink-left
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side left))
  - name: pour-cup-sink-right
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type cup) (name cup-1))) (side right))
  - name: pour-bottle-island-front
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side front))
  - name: pour-bottle-island-back
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side back))
  - name: pour-bottle-island-left
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side left))
  - name: pour-bottle-island-right
    location: island
    scene: scenes/pour-island.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side right))
  - name: pour-bottle-sink-front
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side front))
  - name: pour-bottle-sink-back
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side back))
  - name: pour-bottle-sink-left
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side left))
  - name: pour-bottle-sink-right
    location: sink
    scene: scenes/pour-sink.yaml
    designator: (an action (type pouring) (object (an object (type cup) (name cup-2))) (source (an object (type bottle))) (side right))
  - name: halve-apple-sink
    location: sink
    scene: scenes/cut-apple-sink.yaml
    designator: (an action (type cutting) (object (an object (type apple))))
  - name: quarter-tomato-sink
    location: sink
    scene: scenes/cut-tomato-sink.yaml
    designator: (an action (type cutting) (object (an object (type tomato))) (technique quartering))
  - name: slice-cucumber-island
    location: island
    scene: scenes/cut-cucumber-island.yaml
    designator: (an action (type cutting) (object (an object (type cucumber))))
  - name: pour-glass-bowl-sink
    location: sink
    scene: scenes/pour-glass-bowl-sink.yaml
    designator: (an action (type pouring) (object (an object (type bowl))) (source (an object (type glass))))
  - name: pour-pot-bowl-sink
    location: sink
    scene: scenes/pour-pot-bowl-sink.yaml
    designator: (an action (type pouring) (object (an object (type bowl))) (source (an object (type pot))) (amount 200))
  - name: pour-pitcher-mug-sink
    location: sink
    scene: scenes/pour-pitcher-mug-sink.yaml
    designator: (an action (type pouring) (object (an object (type mug))) (source (an object (type pitcher))) (amount 150))
