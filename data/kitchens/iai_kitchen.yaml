# The IAI kitchen of the thesis' demo, reduced to the boxes that matter for collisions and
# visibility (FACTS.md section 2). Map frame, metres. Each body is an axis-aligned box
# min..max; `surface: true` marks work surfaces that objects can be placed on; `type` is a
# knowledge type (default counter-top for surfaces, furniture otherwise), so that designators
# can name them: (a location (on (an object (type counter-top)))).
name: iai-kitchen
bodies:
  - {name: floor, type: floor, min: [-4.0, -3.0, -0.05], max: [4.0, 5.0, 0.0]}
  - {name: kitchen-island, min: [-1.47, 0.52, 0.0], max: [-0.67, 2.97, 0.851], surface: true}
  - {name: sink-counter, min: [1.28, -0.28, 0.0], max: [1.85, 1.33, 0.85], surface: true}
  # The wall behind the sink counter (the cupboards above it start at 1.4 m).
  - {name: sink-wall, type: wall, min: [1.85, -0.28, 0.0], max: [1.95, 1.33, 2.2]}
