# Reaching over a wall into a bin (docs/spec.md, "Obstacles"), with a
# 0.3 kg part and real actuators (modules/dynamixel.yaml, their stall
# torques as joint efforts, docs/spec.md "Loads"). The robot stands on a
# 5 cm pedestal on the table; parts are picked at two places beside it, on
# its side of a wall 0.2 m tall 0.25 m out, and placed at three in a bin
# behind the wall (inner floor 0.18 m x 0.28 m, walls 0.1 m tall), the
# gripper pointing down and free about the vertical. Every link keeps 1 cm from the table,
# the wall, the bin and the links that are not its neighbours: the arm must
# rise over the wall and come down into the bin, and hold the part there.
name: wall-bin
description: pick beside a wall and place into a bin behind it, 0.3 kg part, Dynamixel servos
chain_axis: +z
modules: 6
catalog: modules/dynamixel.yaml
payload: {mass: 0.3, offset: [0, 0, 0.04]}
reference_point: [6, 10]
clearance: 0.01
self_collision: true
obstacles:
  - {name: table, shape: plane, normal: [0, 0, 1], offset: -0.05}
  - {name: wall, shape: box, size: [0.02, 0.7, 0.2], position: [0.25, 0, 0.05]}
  - {name: bin-floor, shape: box, size: [0.2, 0.3, 0.01], position: [0.39, 0, -0.045]}
  - {name: bin-near, shape: box, size: [0.01, 0.3, 0.1], position: [0.295, 0, 0.0]}
  - {name: bin-far, shape: box, size: [0.01, 0.3, 0.1], position: [0.485, 0, 0.0]}
  - {name: bin-left, shape: box, size: [0.18, 0.01, 0.1], position: [0.39, 0.145, 0.0]}
  - {name: bin-right, shape: box, size: [0.18, 0.01, 0.1], position: [0.39, -0.145, 0.0]}
targets:
  - {position: [0.05, 0.25, 0.03], kind: axis, axis: [0, 0, -1], name: pick-left}
  - {position: [0.05, -0.25, 0.03], kind: axis, axis: [0, 0, -1], name: pick-right}
  - {position: [0.36, 0.07, 0.04], kind: axis, axis: [0, 0, -1], name: bin-a}
  - {position: [0.36, -0.07, 0.04], kind: axis, axis: [0, 0, -1], name: bin-b}
  - {position: [0.43, 0.0, 0.05], kind: axis, axis: [0, 0, -1], name: bin-c}
