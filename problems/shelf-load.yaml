# Placing a 3 kg box on three shelf levels (0.3, 0.6 and 0.9 m up, 0.5 m in
# front of the robot's base on the floor), the tool pointing into the shelf
# (kind: axis, free about it), with actuators of three sizes
# (modules/actuators.yaml): the higher and farther a place, the larger the
# actuators its poses need at the shoulder, and the larger, the heavier the
# arm they carry. The front trades reach against actuator size.
name: shelf-load
description: a 3 kg box onto three shelf levels, actuators of three sizes
chain_axis: +z
modules: 5
catalog: modules/actuators.yaml
payload: {mass: 3.0, offset: [0, 0, 0.08]}
reference_point: [6, 12]
reference_front: ../bench/reference/shelf-load.json.gz
targets:
  - {position: [0.5, 0.15, 0.3], kind: axis, axis: [1, 0, 0], name: low-left}
  - {position: [0.5, -0.15, 0.3], kind: axis, axis: [1, 0, 0], name: low-right}
  - {position: [0.5, 0.15, 0.6], kind: axis, axis: [1, 0, 0], name: middle-left}
  - {position: [0.5, -0.15, 0.6], kind: axis, axis: [1, 0, 0], name: middle-right}
  - {position: [0.5, 0.15, 0.9], kind: axis, axis: [1, 0, 0], name: high-left}
  - {position: [0.5, -0.15, 0.9], kind: axis, axis: [1, 0, 0], name: high-right}
