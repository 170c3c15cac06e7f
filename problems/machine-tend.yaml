# Tending a machine tool through its window (docs/spec.md, "Obstacles"),
# the workcell given as a mesh: the machine's enclosure
# (meshes/machine-cell.stl, written by scripts/workcell_meshes.py) stands on
# the table 0.33 m in front of the robot, its front wall with a window 0.24
# m wide and 0.2 m tall (z 0.12-0.32 m). Inside, a chuck (a cylinder along
# x) takes a part at its face, the tool pointing into it (+x), and a fixture
# takes one from above; outside, two trays beside the robot, the tool
# pointing down. The robot stands on a 5 cm pedestal (the table is the
# plane below it). Every link keeps 1 cm from the enclosure, the chuck, the
# table and its non-neighbour links: the arm must pass through the window.
name: machine-tend
description: load a chuck and a fixture inside a machine enclosure through its window (a mesh), trays outside
chain_axis: +z
modules: 6
reference_point: [6, 8]
clearance: 0.01
self_collision: true
obstacles:
  - {name: enclosure, shape: mesh, file: meshes/machine-cell.stl}
  - {name: chuck, shape: cylinder, radius: 0.06, length: 0.1, position: [0.7, 0, 0.22], rpy: [0, pi/2, 0]}
  - {name: table, shape: plane, normal: [0, 0, 1], offset: -0.05}
targets:
  - {position: [0.6, 0.0, 0.22], kind: axis, axis: [1, 0, 0], name: chuck}
  - {position: [0.5, 0.1, 0.18], kind: axis, axis: [0, 0, -1], name: fixture}
  - {position: [0.1, 0.3, 0.05], kind: axis, axis: [0, 0, -1], name: tray-left}
  - {position: [0.1, -0.3, 0.05], kind: axis, axis: [0, 0, -1], name: tray-right}
