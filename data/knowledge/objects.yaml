# Object knowledge of cutpour (docs/formats.md, "Knowledge files").
# Metres and kilograms. Sizes are the axis-aligned boxes of the thesis demo's meshes
# (FACTS.md section 3); the object frame is at the box centre, x = long side, z = up.
# Fields a type omits are inherited from its is-a parent; mass defaults to 0.2 kg.
# `manipulation:` is reserved per type for grasps, hold poses, slice and tilt offsets,
# gripper opening, effort and tool pairings (filled in by the manipulation knowledge issue).
types:
  thing: {shape: box, mass: 0.2}

  food: {is-a: thing}
  bread: {is-a: food, size: [0.262, 0.097, 0.065], colour: [0.80, 0.60, 0.35, 1.0]}
  weisswurst: {is-a: food, size: [0.110, 0.044, 0.032], colour: [0.95, 0.92, 0.85, 1.0]}

  cutlery: {is-a: thing, colour: [0.75, 0.75, 0.78, 1.0]}
  big-knife: {is-a: cutlery, size: [0.012, 0.372, 0.035]}
  knife: {is-a: cutlery, size: [0.200, 0.021, 0.009]}

  # Containers are open at the top (bottom + four walls) so that liquid can go in.
  container: {is-a: thing, shape: container, wall-thickness: 0.005}
  cup: {is-a: container, size: [0.080, 0.081, 0.088], colour: [0.2, 0.4, 0.8, 1.0]}
  # The bottle is modelled without its neck: an open container of the bottle's bounding box.
  bottle: {is-a: container, size: [0.072, 0.073, 0.180], colour: [0.2, 0.6, 0.3, 1.0]}
