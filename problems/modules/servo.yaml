# Serial-chain servo modules, as servo-bracket arms are built: housings of a
# fixed length whose hinge axes sit off the link axis, a twist servo, a linear
# actuator whose stroke is 60 % of its body, and carbon tubes cut to length.
# Schema: docs/spec.md, "Module catalogs". Masses go into the URDF inertials.
name: servo
modules:
  - name: Tw
    description: twist servo
    length: 0.09
    mass: 0.17
    colour: "#ff7f0e"
    steps:
      - translate: 0.6
      - revolute: {axis: [0, 0, 1], range: [-pi, pi]}
      - translate: 0.4
  - name: Hy
    description: hinge servo (axis y, 20 mm off the link axis)
    length: 0.075
    mass: 0.17
    colour: "#2ca02c"
    steps:
      - translate: 0.5
      - offset: [0.02, 0, 0]
      - revolute: {axis: [0, 1, 0], range: [-1.9, 1.9]}
      - offset: [-0.02, 0, 0]
      - translate: 0.5
  - name: Hx
    description: hinge servo (axis x, 20 mm off the link axis)
    length: 0.075
    mass: 0.17
    colour: "#1f4fd8"
    steps:
      - translate: 0.5
      - offset: [0, 0.02, 0]
      - revolute: {axis: [1, 0, 0], range: [-1.9, 1.9]}
      - offset: [0, -0.02, 0]
      - translate: 0.5
  - name: Ex
    description: elbow servo (hinge about x, output turned 90 degrees)
    length: 0.06
    mass: 0.2
    colour: "#8e44ad"
    steps:
      - translate: 0.5
      - revolute: {axis: [1, 0, 0], range: [-1.6, 1.6]}
      - rotate: {axis: [1, 0, 0], angle: pi/2}
      - translate: 0.5
  - name: Ln
    description: linear actuator (stroke 60 % of the body)
    length: [0.15, 0.35]
    mass: 0.12
    mass_per_metre: 0.9
    colour: "#b01919"
    steps:
      - translate: 1
      - prismatic: {axis: [0, 0, 1], range: [0, 0.6], proportional: true}
  - name: K
    description: carbon tube cut to length
    length: [0.02, 0.45]
    mass_per_metre: 0.15
    colour: "#888888"
    steps:
      - translate: 1
