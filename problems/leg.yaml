# Target-LEG (Kawaharazuka et al., IROS 2024; SPEC.md): 8 foot poses feasible
# for a human leg, hip at the origin (chain axis -z), all with the identity
# orientation.
name: leg
description: Target-LEG, 8 foot poses feasible for a human leg
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: -z
modules: 6
reference_point: [6.0, 8.0]
reference_front: ../bench/reference/leg.json.gz
targets:
  - {position: [0.0, 0.0, -0.5], rpy: [0, 0, 0]}
  - {position: [0.1, 0.0, -0.5], rpy: [0, 0, 0]}
  - {position: [-0.1, 0.0, -0.5], rpy: [0, 0, 0]}
  - {position: [0.0, 0.1, -0.5], rpy: [0, 0, 0]}
  - {position: [0.0, 0.0, -0.8], rpy: [0, 0, 0]}
  - {position: [0.2, 0.0, -0.8], rpy: [0, 0, 0]}
  - {position: [-0.2, 0.0, -0.8], rpy: [0, 0, 0]}
  - {position: [0.0, 0.2, -0.8], rpy: [0, 0, 0]}
