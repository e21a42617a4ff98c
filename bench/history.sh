#!/usr/bin/env bash
# SPH3D benchmarks: the measured gain of each optimisation of the pair loop.
# Builds the library of each listed commit (git worktrees under out/history,
# not in git) and runs the same dam-break window (bench/in.window_sph3d of the
# current tree: state at t = 0.2 s, dr = 0.04 m, 1 rank, adaptive time step,
# skin 0.5 h, 200 steps) with each, REPEAT times, alternating; writes
# docs/benchmarks/history.json. Needs the state of bench/bench.py (run
# 'bench/bench.py states' first). Usage: bench/history.sh [REPEAT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repeat=${1:-2}
hdr=$(bash "$root/tools/setup.sh")
state="$root/out/bench/full/state_default/sph3d.data"
[ -f "$state" ] || { echo "history: no state; run bench/bench.py states" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
commits="07e2e8e 00c3014 7d3c385 2388cf8 98a4893 7b51a06 c380b4b b489f24"
work="$root/out/history"
mkdir -p "$work"
for c in $commits; do
  sha=$(git -C "$root" rev-parse --short "$c")
  d="$work/$sha"
  if [ ! -f "$d/build/libsph3d.so" ]; then
    rm -rf "$d"; git -C "$root" worktree add -f --detach "$d" "$sha" > /dev/null 2>&1 || { rm -rf "$d"; git -C "$root" worktree prune; git -C "$root" worktree add -f --detach "$d" "$sha" > /dev/null; }
    cmake -S "$d" -B "$d/build" -DLAMMPS_SOURCE_DIR="$hdr" > /dev/null
    cmake --build "$d/build" -j 2 > /dev/null
  fi
done
out="$root/docs/benchmarks/history.json"
echo "[" > "$out.tmp"
first=1
for r in $(seq 1 "$repeat"); do
  for c in $commits; do
    sha=$(git -C "$root" rev-parse --short "$c")
    msg=$(git -C "$root" log -1 --format=%s "$sha" | sed 's/"/\\"/g')
    wd="$work/run_${sha}_$r"; mkdir -p "$wd"
    (cd "$wd" && SPH3D_LIBRARY="$work/$sha/build/libsph3d.so" PYTHONPATH="$root/python" \
      lmp -in "$root/bench/in.window_sph3d" -var data "$state" -var balance none -var counts no -log log.lammps > /dev/null)
    loop=$(grep "Loop time" "$wd/log.lammps" | awk '{print $4}')
    steps=$(grep "Loop time" "$wd/log.lammps" | awk '{print $9}')
    [ $first = 1 ] || echo "," >> "$out.tmp"; first=0
    printf '{"commit": "%s", "round": %d, "loop_s": %s, "steps": %s, "subject": "%s"}' \
      "$sha" "$r" "$loop" "$steps" "$msg" >> "$out.tmp"
    echo "history: $sha round $r: $loop s for $steps steps" >&2
  done
done
echo "]" >> "$out.tmp"
mv "$out.tmp" "$out"
