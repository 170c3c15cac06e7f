# A table-top pick-and-place task for the servo catalog: the arm stands on the
# table (root at the origin, growing up), and at each of six places over the
# table the gripper must point straight down; its rotation about the vertical
# is free (kind: axis), as a suction or parallel gripper's would be.
name: servo-pick
description: table-top pick and place, gripper down, free about the vertical (servo catalog)
chain_axis: +z
modules: 6
catalog: modules/servo.yaml
reference_point: [6, 8]
reference_front: ../bench/reference/servo-pick.json.gz
targets:
  - {position: [0.25, 0.15, 0.05], kind: axis, axis: [0, 0, -1], name: bin-left}
  - {position: [0.25, -0.15, 0.05], kind: axis, axis: [0, 0, -1], name: bin-right}
  - {position: [0.35, 0.0, 0.05], kind: axis, axis: [0, 0, -1], name: front}
  - {position: [0.15, 0.0, 0.15], kind: axis, axis: [0, 0, -1], name: near-high}
  - {position: [0.3, 0.1, 0.15], kind: axis, axis: [0, 0, -1], name: left-high}
  - {position: [0.3, -0.1, 0.15], kind: axis, axis: [0, 0, -1], name: right-high}
