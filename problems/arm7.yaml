# Target-ARM's seven poses (arm.yaml) for chains of 7 modules: 279,936
# genomes, 123,958 canonical structures (rdopt enumerate counts them). Its
# exhaustive reference front was made by `mpirun -np 3 rdopt enumerate
# --mpi` on a 2-core machine in 21 minutes (bench/reference/README.md).
name: arm7
description: Target-ARM with 7 modules
root:
  position: [0, 0, 0]
  rpy: [0, 0, 0]
chain_axis: -z
modules: 7
reference_point: [6.0, 8.0]
reference_front: ../bench/reference/arm7.csv.gz
targets:
  - {position: [0.3, 0.2, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.3, -0.2, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.6, 0.0, 0.0], rpy: [0, -pi/2, 0]}
  - {position: [0.3, 0.2, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.3, 0.0, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.3, -0.2, -0.3], rpy: [0, -pi/2, 0]}
  - {position: [0.0, 0.0, -0.6], rpy: [0, 0, 0]}
