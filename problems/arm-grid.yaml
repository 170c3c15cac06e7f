# ARM's box as a workspace: the 0.3 x 0.4 x 0.3 m box of Target-ARM's six
# forward poses (x 0.3-0.6, y -0.2-0.2, z -0.3-0) as a 9 x 9 x 9 grid, every
# pose with ARM's orientation rpy (0, -pi/2, 0); the arm hangs from the
# shoulder as in ARM. 729 targets (arm-grid.csv, by scripts/large_tasks.py);
# the reference point gives each target ARM's 0.75 of E_task.
name: arm-grid
description: ARM's box as a 9 x 9 x 9 grid of poses (729 targets)
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: -z
modules: 6
reference_point: [546.75, 8.0]
reference_front: ../bench/reference/arm-grid.csv.gz
targets_csv: arm-grid.csv
