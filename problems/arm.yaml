# Target-ARM (Kawaharazuka et al., IROS 2024; SPEC.md): 7 poses feasible for a
# human arm. The arm hangs from the shoulder (chain axis -z). Six poses on a
# 0.3 x 0.4 x 0.3 m box in front of the shoulder share the orientation
# rpy (0, -pi/2, 0) (frame x = world up, frame z = world -x: the hanging arm
# swung forward); one pose hangs straight down.
name: arm
description: Target-ARM, 7 poses feasible for a human arm
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: -z
modules: 6
reference_point: [6.0, 8.0]
reference_front: ../bench/reference/arm.json.gz
targets:
  - {position: [0.3, 0.2, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.3, -0.2, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.6, 0.0, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.3, 0.2, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.3, 0.0, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.3, -0.2, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.0, 0.0, -0.6], rpy: [0, 0, 0]}
