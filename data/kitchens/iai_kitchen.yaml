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
# Named viewpoints for pictures (`cutpour render --camera NAME`, docs/render.md): eye and target
# in map (m), fov the horizontal field of view (degrees); image up is map z.
cameras:
  - {name: kitchen, eye: [-2.8, -1.6, 3.0], target: [0.4, 1.0, 0.6], fov: 60}
  - {name: sink, eye: [0.1, 1.9, 2.1], target: [1.45, 0.55, 0.9], fov: 60}
  - {name: sink-close, eye: [1.45, -0.55, 1.6], target: [1.45, 0.65, 0.88], fov: 55}
  - {name: island, eye: [-2.5, 1.7, 1.9], target: [-0.8, 0.9, 0.9], fov: 60}
  - {name: island-close, eye: [-0.95, 2.35, 1.6], target: [-0.9, 0.9, 0.88], fov: 55}
