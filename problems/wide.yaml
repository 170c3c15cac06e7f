# Target-WIDE (Kawaharazuka et al., IROS 2024; SPEC.md): 9 poses over a wide
# range, for an industrial robot standing on the floor (chain axis +z). One pose
# 0.5 m above the base with the identity orientation; eight on the base plane at
# radius r = 0.3 and 0.5 m along +-x and +-y, each with its z axis pointing
# radially outward and its x axis down: position (r cos a, r sin a, 0),
# rpy (0, pi/2, a), a in {0, pi/2, pi, -pi/2}.
name: wide
description: Target-WIDE, 9 poses over a wide range for an industrial robot
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: +z
modules: 6
reference_point: [6.0, 8.0]
reference_front: ../bench/reference/wide.json.gz
targets:
  - {position: [0.0, 0.0, 0.5], rpy: [0, 0, 0]}
  - {position: [0.3, 0.0, 0.0], rpy: [0, pi/2, 0]}
  - {position: [0.0, 0.3, 0.0], rpy: [0, pi/2, pi/2]}
  - {position: [-0.3, 0.0, 0.0], rpy: [0, pi/2, pi]}
  - {position: [0.0, -0.3, 0.0], rpy: [0, pi/2, -pi/2]}
  - {position: [0.5, 0.0, 0.0], rpy: [0, pi/2, 0]}
  - {position: [0.0, 0.5, 0.0], rpy: [0, pi/2, pi/2]}
  - {position: [-0.5, 0.0, 0.0], rpy: [0, pi/2, pi]}
  - {position: [0.0, -0.5, 0.0], rpy: [0, pi/2, -pi/2]}
