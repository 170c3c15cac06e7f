# A walking foot's path in Target-LEG's frame (hip at the origin, the leg
# growing down): the stance from x = +0.2 to -0.2 m at z = -0.75 m, then the
# swing back on a half ellipse rising to z = -0.60 m, 0.05 m to the side, the
# foot flat throughout. 200 poses (leg-step.csv, by scripts/large_tasks.py);
# the reference point gives each target LEG's 0.75 of E_task.
name: leg-step
description: a walking foot's stance and swing, 200 flat-foot poses (LEG's frame)
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: -z
modules: 6
reference_point: [150.0, 8.0]
reference_front: ../bench/reference/leg-step.csv.gz
targets_csv: leg-step.csv
