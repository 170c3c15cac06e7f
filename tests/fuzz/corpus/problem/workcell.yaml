chain_axis: +z
modules: 3
targets:
  - {position: [0.3, 0, 0.2], kind: position}
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.04], position: [0.5, 0, -0.02]}
  - {name: post, shape: cylinder, radius: 0.05, length: 0.6, position: [0.3, 0.3, 0.3], rpy: [0, 0, 0]}
  - {name: ball, shape: sphere, radius: 0.1, position: [0.4, -0.3, 0.2]}
  - {name: rail, shape: capsule, radius: 0.02, length: 0.8, position: [0.2, 0, 0.5], quaternion: [1, 0, 0, 0]}
  - {name: floor, shape: plane, normal: [0, 0, 1], offset: 0}
clearance: 0.01
self_collision: true
