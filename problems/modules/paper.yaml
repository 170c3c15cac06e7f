# The six joint modules of Kawaharazuka et al. (IROS 2024), as SPEC.md fixes
# them: the default catalog of a problem that names none. Schema: docs/spec.md,
# "Module catalogs". Steps run from the module's proximal to its distal end;
# "translate: f" moves by f*L along the link axis.
name: paper
modules:
  - name: R
    description: roll
    length: [0.1, 0.5]
    colour: "#1f4fd8"
    steps:
      - translate: 0.5
      - revolute: {axis: [1, 0, 0], range: [-0.75*pi, 0.75*pi]}
      - translate: 0.5
  - name: P
    description: pitch
    length: [0.1, 0.5]
    colour: "#2ca02c"
    steps:
      - translate: 0.5
      - revolute: {axis: [0, 1, 0], range: [-0.75*pi, 0.75*pi]}
      - translate: 0.5
  - name: Y
    description: yaw
    length: [0.01, 0.5]
    colour: "#ff7f0e"
    steps:
      - translate: 0.5
      - revolute: {axis: [0, 0, 1], range: [-2*pi, 2*pi]}
      - translate: 0.5
  - name: O
    description: two-axis
    length: [0.1, 0.5]
    colour: "#8e44ad"
    steps:
      - translate: 0.5
      - revolute: {axis: [1, 0, 0], range: [-0.75*pi, 0.75*pi]}
      - revolute: {axis: [0, 1, 0], range: [-0.75*pi, 0.75*pi]}
      - translate: 0.5
  - name: S
    description: prismatic
    length: [0.1, 0.5]
    colour: "#b01919"
    steps:
      - translate: 1
      - prismatic: {axis: [0, 0, 1], range: [0, 1], proportional: true}
  - name: F
    description: fixed
    length: [0.01, 0.5]
    colour: "#888888"
    steps:
      - translate: 1
