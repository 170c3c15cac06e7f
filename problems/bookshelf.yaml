# Reaching into a bookshelf beside the robot (docs/spec.md, "Obstacles"):
# a shelf 0.3 m deep, 0.8 m wide and 0.64 m tall, its front 0.35 m from the
# base, three boards (0.02 m thick) and its sides and back as boxes; the
# floor 10 cm below the base flange (the robot on a pedestal). Four targets
# sit in the two compartments, left and right at different depths, the tool
# pointing into the shelf (kind axis, free about it). Every link keeps 1 cm
# from every board, and from the links that are not its neighbours: an
# elbow that would pass through a board must go round it, and a short arm
# must reach in over the front edge.
name: bookshelf
description: four targets inside a bookshelf's two compartments, its boards as obstacles
chain_axis: +z
modules: 5
reference_point: [6, 8]
reference_front: ../bench/reference/bookshelf.csv.gz
clearance: 0.01
self_collision: true
obstacles:
  - {name: bottom-board, shape: box, size: [0.3, 0.8, 0.02], position: [0.5, 0, 0.01]}
  - {name: middle-board, shape: box, size: [0.3, 0.8, 0.02], position: [0.5, 0, 0.32]}
  - {name: top-board, shape: box, size: [0.3, 0.8, 0.02], position: [0.5, 0, 0.63]}
  - {name: left-side, shape: box, size: [0.3, 0.02, 0.64], position: [0.5, 0.41, 0.32]}
  - {name: right-side, shape: box, size: [0.3, 0.02, 0.64], position: [0.5, -0.41, 0.32]}
  - {name: back, shape: box, size: [0.02, 0.84, 0.64], position: [0.66, 0, 0.32]}
  - {name: floor, shape: plane, normal: [0, 0, 1], offset: -0.1}
targets:
  - {position: [0.5, 0.2, 0.17], kind: axis, axis: [1, 0, 0], name: low-left}
  - {position: [0.55, -0.15, 0.15], kind: axis, axis: [1, 0, 0], name: low-right}
  - {position: [0.45, 0.25, 0.46], kind: axis, axis: [1, 0, 0], name: high-left}
  - {position: [0.55, -0.2, 0.5], kind: axis, axis: [1, 0, 0], name: high-right}
