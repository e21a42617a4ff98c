#!/bin/bash
# A/B/A/B of two builds of SPH3D on the bench window, one after the other (1 rank), ROUNDS times; prints
# each run's loop time, then per build the fastest and the median (this host's timings drift by 10-40 %
# from minute to minute: the fastest run is the least disturbed one).
#   bench/ab_alternate.sh LIB_A LIB_B [ROUNDS (6)] [STEPS (300)] [EXTRA lmp args, e.g. "-var pextra 'simd portable'"]
set -e
ROOT=$(cd "$(dirname "$0")/.." && pwd)
A=$1; B=$2; ROUNDS=${3:-6}; STEPS=${4:-300}; EXTRA=${5:-}
ST=$ROOT/out/bench/full/state_default/sph3d.data
[ -f "$A" ] && [ -f "$B" ] && [ -f "$ST" ] || { echo "usage: $0 LIB_A LIB_B [ROUNDS] [STEPS] (and $ST)"; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 PYTHONPATH=$ROOT/python OMP_NUM_THREADS=1
W=$ROOT/out/ab_alt; mkdir -p $W
: > $W/times
for r in $(seq $ROUNDS); do
  for lab in A B; do
    (cd $W && eval SPH3D_LIBRARY=${!lab} lmp -in $ROOT/bench/in.window_sph3d -var data $ST -var dr 0.04 \
       -var steps $STEPS -var balance none $EXTRA -log log.$lab > /dev/null 2>&1)
    t=$(grep "Loop time" $W/log.$lab | awk '{print $4}')
    echo "round $r $lab $t"; echo "$lab $t" >> $W/times
  done
done
for lab in A B; do
  grep "^$lab " $W/times | awk -v l=$lab '{print $2}' | sort -g | awk -v l=$lab '{a[NR]=$1} END {printf "%s: fastest %.3f s, median %.3f s over %d runs\n", l, a[1], (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2), NR}'
done
