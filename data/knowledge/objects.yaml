# Object knowledge of cutpour (docs/formats.md, "Knowledge files").
# Metres, kilograms, degrees for angles, newtons for efforts. Sizes are the axis-aligned boxes
# of the thesis demo's meshes (FACTS.md section 3); the object frame is at the box centre,
# x = long side, z = up. Knives lie flat: x along the knife (handle at -x, tip at +x),
# y across the blade (cutting edge on the -y side), z through the blade's thickness.
# Fields a type omits are inherited from its is-a parent; mass defaults to 0.2 kg.
#
# `manipulation:` (docs/formats.md) holds grasps, how food is held and cut, a knife's edge and
# how containers pour. Grasp and lip positions are in the object's work frame (z up, y along
# an elongated object's long axis toward the robot's left, x away from the robot) unless
# `grasp-frame: object`. A grasp is a tool-frame pose: `approach` is the gripper's x (palm to
# fingertips), `up` its z; the fingers close along y.
types:
  thing:
    shape: box
    mass: 0.2
    manipulation: {opening: 0.10, effort: 50, pregrasp: 0.15, lift: 0.15}

  # The kitchen's bodies (data/kitchens): their types, so that designators can name them.
  furniture: {}
  counter-top: {is-a: furniture}
  floor: {is-a: furniture}
  wall: {is-a: furniture}

  food: {is-a: thing}
  bread:
    is-a: food
    size: [0.262, 0.097, 0.065]
    colour: [0.80, 0.60, 0.35, 1.0]
    manipulation:
      # The loaf (0.097 m across) is wider than the gripper opens: the free hand presses
      # on its end from above, 0.1 m from the centre (FACTS.md left-hold / right-hold).
      hold: {offset: 0.10, mode: press}
      # A bread knife saws through the crust (docs/plans.md, "Strokes").
      cut: {tools: [big-knife], stroke: sawing, thickness: 0.02, above: 0.03, stop: 0.0005, clearance: 0.05}
      # A narrower loaf (under the gripper's 0.09 m) is taken up from above, the fingers
      # closing across it, to lay it down turned when it points at the robot (docs/plans.md,
      # "Turning the food"); the resolver refuses the grasp for a loaf wider than that.
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18
  # A baguette: 250 g, about 0.6 m long and 6 cm across (docs/world.md, "Object types").
  # Longer than the cutting board, it is cut where it lies; sawn as bread is, held with the
  # fingers closed across it 0.25 m from its middle.
  baguette:
    is-a: bread
    size: [0.60, 0.060, 0.055]
    mass: 0.25
    colour: [0.85, 0.66, 0.38, 1.0]
    manipulation:
      hold: {offset: 0.25, mode: grasp, depth: 0.012}
  weisswurst:
    is-a: food
    size: [0.110, 0.044, 0.032]
    colour: [0.95, 0.92, 0.85, 1.0]
    manipulation:
      hold: {offset: 0.04, mode: grasp, depth: 0.012}
      cut: {tools: [knife, big-knife], thickness: 0.02, above: 0.03, stop: 0.0005, clearance: 0.035}
      # Taken up from above, the fingers closing across it (FACTS.md: top grasp), to lay it down
      # turned when it points at the robot (docs/plans.md, "Turning the food").
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18

  # Long foods of typical sizes (docs/world.md, "Object types": masses from USDA FoodData
  # Central's portion weights, lengths from their portion descriptions, the widths from the
  # mass at the food's density), boxes of their bounding size as bread and weisswurst are.
  # Narrower than the gripper opens, they are held with the fingers closed across them.
  cucumber:
    is-a: food
    size: [0.210, 0.044, 0.044]
    mass: 0.301
    colour: [0.22, 0.45, 0.16, 1.0]
    manipulation:
      hold: {offset: 0.07, mode: grasp, depth: 0.016}
      # The blade passes 18 mm from the pads (12 mm each side of the hold): quartered with one
      # hold down to 0.168 m long (4 x (0.03 + 0.012)).
      cut: {tools: [big-knife, knife], thickness: 0.01, above: 0.03, stop: 0.0005, clearance: 0.03}
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18
  carrot:
    is-a: food
    size: [0.180, 0.028, 0.028]
    mass: 0.061
    colour: [0.93, 0.47, 0.11, 1.0]
    manipulation:
      hold: {offset: 0.06, mode: grasp, depth: 0.010}
      cut: {tools: [knife, big-knife], thickness: 0.01, above: 0.03, stop: 0.0005, clearance: 0.035}
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18

  # Round foods (docs/world.md, "Round foods"): ellipsoids of a medium one's USDA FoodData
  # Central diameter, their height from the same mass at the food's density. They are halved
  # by default and held from above, the closed fingers bearing down on the top (sliced: on
  # its crest) so that they cannot roll.
  apple:
    is-a: food
    shape: ellipsoid
    rolling-friction: 0.005
    size: [0.076, 0.076, 0.070]
    mass: 0.182
    colour: [0.78, 0.12, 0.10, 1.0]
    manipulation:
      hold: {offset: 0.026, mode: press}
      cut: {tools: [knife, big-knife], technique: halving, thickness: 0.01, above: 0.03, stop: 0.0005, clearance: 0.02}
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18
  tomato:
    is-a: food
    shape: ellipsoid
    rolling-friction: 0.005
    size: [0.066, 0.066, 0.054]
    mass: 0.123
    colour: [0.86, 0.16, 0.10, 1.0]
    manipulation:
      hold: {offset: 0.023, mode: press}
      cut: {tools: [knife, big-knife], technique: halving, thickness: 0.008, above: 0.03, stop: 0.0005, clearance: 0.018}
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18
  onion:
    is-a: food
    shape: ellipsoid
    rolling-friction: 0.005
    size: [0.064, 0.064, 0.058]
    mass: 0.110
    colour: [0.80, 0.62, 0.36, 1.0]
    manipulation:
      hold: {offset: 0.023, mode: press}
      cut: {tools: [big-knife, knife], technique: halving, thickness: 0.006, above: 0.03, stop: 0.0005, clearance: 0.018}
      grasps:
        top: {position: [0, 0, 0], approach: [0, 0, -1], up: [0, 1, 0]}
      pregrasp: 0.18

  # A board to cut on: the knife goes down to it and no deeper.
  cutting-board:
    is-a: thing
    size: [0.40, 0.28, 0.025]
    mass: 0.8
    colour: [0.72, 0.55, 0.36, 1.0]

  # A block to keep knives in, standing: four vertical slots across its x, each 8 mm wide and
  # 8 cm long between 2 cm end walls; two 0.23 m deep for long knives, two 0.11 m for short ones
  # (a knife stands in the deepest free slot that leaves 30 % of it above the top: scene `in:`).
  # Of the size of common wooden blocks (about 0.10 x 0.12 x 0.24 m, 1 kg). Never carried.
  knife-block:
    is-a: thing
    shape: slotted
    size: [0.10, 0.12, 0.24]
    wall-thickness: 0.02
    slots: [[0.008, 0.23], [0.008, 0.23], [0.008, 0.11], [0.008, 0.11]]
    mass: 1.0
    colour: [0.55, 0.38, 0.22, 1.0]

  cutlery:
    is-a: thing
    colour: [0.75, 0.75, 0.78, 1.0]
    manipulation: {grasp-frame: object, opening: 0.02, pregrasp: 0.20, lift: 0.15}
  big-knife:
    is-a: cutlery
    size: [0.372, 0.035, 0.003]
    manipulation:
      # The handle (the last 0.12 m) is taken from its end, the hand pointing along the knife
      # and the fingers closing across the blade's thickness (across its width they shoved the
      # knife sideways and twisted it in the hand), 12 mm toward the spine: with the blade
      # upright the finger pads (20 mm tall) and the palm (50 mm) stay above the edge line.
      # The lower finger goes under the handle, so the knife must lie with its handle free
      # (overhanging the board's edge, over the counter) and the hand opens only 2 cm.
      # `front` is the thesis' grasp (from the robot's side, fingers closing across the
      # blade's thickness): for a knife lying flat its lower finger would be in the counter, so
      # resolving refuses it with that reason.
      # `top` pinches the handle from above across its width, the fingertips 0.5 mm over what
      # the knife lies on: it takes up a knife lying flat with no edge under its handle, to lay
      # it with the handle over an edge for `handle` (docs/plans.md, "The knife laid at an
      # edge"). It does not cut: the lower finger would be under the edge line. `blade` is the
      # same pinch on the middle of the blade, for a knife whose handle lies out of reach.
      grasps:
        handle: {position: [-0.126, 0.012, 0], approach: [1, 0, 0], up: [0, 1, 0]}
        front: {position: [-0.126, 0, 0], approach: [0, 1, 0], up: [1, 0, 0]}
        top: {position: [-0.126, 0, 0.009], approach: [0, 0, -1], up: [1, 0, 0]}
        blade: {position: [0.06, 0, 0.009], approach: [0, 0, -1], up: [1, 0, 0]}
        tip: {position: [0.15, 0, 0.009], approach: [0, 0, -1], up: [1, 0, 0]}
      # The blade (the first 0.25 m from the tip) stays upright, vertical to the board, while
      # cutting, held in the `handle` or `front` grasp.
      edge: {position: [0.06, -0.0175, 0], along: [1, 0, 0], spine: [0, 1, 0], lean: 0, length: 0.25, grasps: [handle, front]}
  knife:
    is-a: cutlery
    size: [0.200, 0.021, 0.005]
    manipulation:
      # As the big knife's, 8 mm toward the spine: the pads' middle stays on the narrower blade,
      # their lower end above the edge line (the palm, 2 cm behind the handle's end, is not).
      grasps:
        handle: {position: [-0.06, 0.008, 0], approach: [1, 0, 0], up: [0, 1, 0]}
        front: {position: [-0.06, 0, 0], approach: [0, 1, 0], up: [1, 0, 0]}
        top: {position: [-0.06, 0, 0.008], approach: [0, 0, -1], up: [1, 0, 0]}
        blade: {position: [0.04, 0, 0.008], approach: [0, 0, -1], up: [1, 0, 0]}
        tip: {position: [0.08, 0, 0.008], approach: [0, 0, -1], up: [1, 0, 0]}
      edge: {position: [0.04, -0.0105, 0], along: [1, 0, 0], spine: [0, 1, 0], lean: 0, length: 0.11, grasps: [handle, front]}

  # Containers are open at the top (bottom + four walls) so that liquid can go in.
  container:
    is-a: thing
    shape: container
    wall-thickness: 0.005
    manipulation:
      # From the robot's side (front) or from an arm's own side (left, right), pitched 20
      # degrees down so that the forearm rises clear of the counter, 2 cm over the middle; a
      # tilt about the hand's approach axis is then mostly a wrist roll.
      grasps:
        front: {position: [-0.01, 0, 0.02], approach: [0.9396926, 0, -0.3420201], up: [0.3420201, 0, 0.9396926]}
        left: {position: [0, 0.01, 0.02], approach: [0, -0.9396926, -0.3420201], up: [0, -0.3420201, 0.9396926]}
        right: {position: [0, -0.01, 0.02], approach: [0, 0.9396926, -0.3420201], up: [0, 0.3420201, 0.9396926]}
        # The thesis' cup-back grasp: from the far side, the arm reaching round the container.
        back: {position: [0.01, 0, 0.02], approach: [-0.9396926, 0, -0.3420201], up: [-0.3420201, 0, 0.9396926]}
      pregrasp: 0.12
      lift: 0.15
      pour: {from: true, into: true, tilt-angle: 100, duration: 2.0}
  cup:
    is-a: container
    size: [0.080, 0.081, 0.088]
    colour: [0.2, 0.4, 0.8, 1.0]
    manipulation:
      # Where the source's lip goes, per side: 1 cm inside the cup's rim on that side, low over
      # it (resolving raises it until the pre-tilted source's wall clears the rim: 4 cm over it
      # at a 30 degree pre-tilt, coming down to 1.9 cm as the source leans to 55). The original put the lip 10 cm over a cup (its 0.085 m lateral
      # offsets put the gripper, not the lip, there, and its "front" entry was declared as left).
      pour:
        lip:
          left: [0, 0.02, 0.05]
          right: [0, -0.02, 0.05]
          front: [-0.02, 0, 0.05]
          back: [0.02, 0, 0.05]
  # A drinking glass (a 300 ml tumbler: 7.5 cm across, 11.5 cm tall, walls 3 mm) and a cereal
  # bowl (15 cm across, 6.5 cm deep, about 1 l to the brim), square in plan as the cup is; the
  # source's lip goes 2 cm (the glass) or 3.5 cm (the bowl) inside the rim.
  glass:
    is-a: container
    size: [0.075, 0.075, 0.115]
    wall-thickness: 0.003
    mass: 0.25
    colour: [0.80, 0.90, 0.95, 0.6]
    manipulation:
      pour:
        lip:
          left: [0, 0.0175, 0.07]
          right: [0, -0.0175, 0.07]
          front: [-0.0175, 0, 0.07]
          back: [0.0175, 0, 0.07]
  bowl:
    is-a: container
    size: [0.150, 0.150, 0.065]
    mass: 0.35
    colour: [0.92, 0.88, 0.80, 1.0]
    manipulation:
      # Too wide for one hand to take (the gripper opens 0.09 m): poured into, not from.
      pour:
        from: false
        lip:
          left: [0, 0.04, 0.045]
          right: [0, -0.04, 0.045]
          front: [-0.04, 0, 0.045]
          back: [0.04, 0, 0.045]
  # Containers with handles (docs/world.md, "Handles"): each handle is a box against the wall
  # (out from it, along it, up) that the fingers close on, and a grasp of its name.
  # A ceramic mug (11 oz: 8.2 cm across, 9.5 cm tall, walls 5 mm, 330 g), its handle on its -y
  # side (a right-handed setting seen from the robot): 3.5 cm out, 1.2 cm thick, 6.5 cm tall.
  mug:
    is-a: container
    size: [0.082, 0.082, 0.095]
    mass: 0.33
    colour: [0.85, 0.30, 0.25, 1.0]
    handles:
      - {side: -y, size: [0.035, 0.012, 0.065], z: 0.005}
    manipulation:
      pour:
        lip:
          left: [0, 0.02, 0.055]
          right: [0, -0.02, 0.055]
          front: [-0.02, 0, 0.055]
          back: [0.02, 0, 0.055]
  # A 1 l glass pitcher (10.5 cm across, 19.5 cm tall, walls 3 mm, 450 g): wider than the
  # gripper opens, so it is taken by its handle only (4.5 cm out, 1.5 cm thick, 12 cm tall).
  pitcher:
    is-a: container
    size: [0.105, 0.105, 0.195]
    wall-thickness: 0.003
    mass: 0.45
    colour: [0.75, 0.88, 0.92, 0.6]
    handles:
      - {side: -y, size: [0.045, 0.015, 0.12], z: 0.02}
    spout: {side: +y, width: 0.03, depth: 0.02}
    manipulation:
      pour:
        lip:
          left: [0, 0.03, 0.105]
          right: [0, -0.03, 0.105]
          front: [-0.03, 0, 0.105]
          back: [0.03, 0, 0.105]
  # A 20 cm steel pot (11 cm tall, about 4 l, walls 3 mm, 1.1 kg) with two flat side handles
  # near the rim (4.5 cm out, 7 cm wide, 1.5 cm thick: the fingers close across their
  # thickness, one above and one below). Poured into, and from with both hands (by default 0.6
  # l, 15 % of it). Its pouring lip, a 4 cm notch in the wall between the handles, keeps the
  # stream narrower than a bowl: over the whole 19 cm rim a 15 cm bowl caught 77 % of it.
  pot:
    is-a: container
    size: [0.20, 0.20, 0.11]
    wall-thickness: 0.003
    mass: 1.1
    colour: [0.62, 0.63, 0.66, 1.0]
    handles:
      - {name: left-handle, side: +y, size: [0.045, 0.07, 0.015], z: 0.045}
      - {name: right-handle, side: -y, size: [0.045, 0.07, 0.015], z: 0.045}
    spout: {side: +x, width: 0.04, depth: 0.04}
    manipulation:
      # Taken by both handles, one in each hand, and tilted by both arms together. Each hand
      # comes in from its side only as far as clears the handle's 4.5 cm.
      pregrasp: 0.07
      pour:
        from: true
        hands: 2
        fill: 0.15
        lip:
          left: [0, 0.06, 0.065]
          right: [0, -0.06, 0.065]
          front: [-0.06, 0, 0.065]
          back: [0.06, 0, 0.065]
  # The bottle is modelled without its neck: an open container of the bottle's bounding box.
  bottle:
    is-a: container
    size: [0.072, 0.073, 0.180]
    colour: [0.2, 0.6, 0.3, 1.0]
    manipulation:
      pour:
        pre-tilt: 55
        lip:
          left: [0, 0.026, 0.095]
          right: [0, -0.026, 0.095]
          front: [-0.026, 0, 0.095]
          back: [0.026, 0, 0.095]
