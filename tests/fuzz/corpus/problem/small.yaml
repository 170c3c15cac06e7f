name: t
modules: 2
reference_point: [3, 4]
targets:
  - {position: [0.1, 0, 0.2], quaternion: [1, 0, 0, 0]}
  - {position: [0, 0.1, 0.3], rpy: [0, -pi/2, 3*pi/4]}
