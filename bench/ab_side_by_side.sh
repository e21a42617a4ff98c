#!/bin/bash
# A/B of two builds of SPH3D on the bench window, run side by side (one rank each, at the same moment), so
# that a busy host slows both alike; prints the loop-time ratio B/A and the list-build-time ratio per round.
#   bench/ab_side_by_side.sh LIB_A LIB_B [ROUNDS (4)] [STEPS (600)]
# The window's state is out/bench/full/state_default/sph3d.data (bench/bench.py states writes it).
set -e
ROOT=$(cd "$(dirname "$0")/.." && pwd)
A=$1; B=$2; ROUNDS=${3:-4}; STEPS=${4:-600}
ST=$ROOT/out/bench/full/state_default/sph3d.data
[ -f "$A" ] && [ -f "$B" ] && [ -f "$ST" ] || { echo "usage: $0 LIB_A LIB_B [ROUNDS] [STEPS] (and $ST)"; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 PYTHONPATH=$ROOT/python OMP_NUM_THREADS=1
W=$ROOT/out/ab; mkdir -p $W/A $W/B
last() { grep -B1 "Loop time" $1 | head -1 | awk '{print $7}'; }
loop() { grep "Loop time" $1 | awk '{print $4}'; }
for r in $(seq $ROUNDS); do
  for lab in A B; do
    (cd $W/$lab && SPH3D_LIBRARY=${!lab} lmp -in $ROOT/bench/in.window_sph3d -var data $ST -var dr 0.04 \
       -var steps $STEPS -var balance none -log log.lammps > out 2>&1) &
  done
  wait
  a=$(loop $W/A/log.lammps); b=$(loop $W/B/log.lammps)
  echo "round $r: loop A $a s, B $b s, B/A $(awk "BEGIN {printf \"%.3f\", $b/$a}"); list builds B/A" \
       "$(awk "BEGIN {printf \"%.3f\", $(last $W/B/log.lammps)/$(last $W/A/log.lammps)}")"
done
