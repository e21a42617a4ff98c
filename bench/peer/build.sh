#!/usr/bin/env bash
# Builds the peer of the benchmarks: LAMMPS's own SPH package (pair
# sph/taitwater/morris and sph/taitwater, fix sph, fix sph/stationary, atom_style sph) from the
# Debian source package of the installed LAMMPS, as a library attached to the
# stock Debian LAMMPS like SPH3D (bench/peer/peer_attach.cpp). Nothing of it is
# committed: sources and library live in the cache ($SPH3D_CACHE or
# ~/.cache/sph3d/peer-<version>). Same compiler and flags as SPH3D's own build
# (CMakeLists.txt: -O3 -DNDEBUG -fno-math-errno). Prints the library's path last.
# Idempotent (rebuilds when this script's flags or peer_attach.cpp change).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
hdr=$(bash "$here/../../tools/setup.sh")            # matching headers (and the tarball) in the cache
cache=$(dirname "$(dirname "$hdr")")
srcver=$(cat "$hdr/../debian-version")
upstream=${srcver%-*}; upstream=${upstream#*:}
dest="$cache/peer-$srcver"
lib="$dest/libsphpeer.so"
files="atom_vec_sph fix_sph fix_sph_stationary pair_sph_taitwater pair_sph_taitwater_morris"
flags="-std=c++11 -O3 -DNDEBUG -fno-math-errno -fPIC -DLAMMPS_SMALLBIG -DOMPI_SKIP_MPICXX"
if [ ! -f "$lib" ] || [ "$here/peer_attach.cpp" -nt "$lib" ] || [ "$(cat "$dest/flags" 2>/dev/null)" != "$flags" ]; then
  tarball="$cache/lammps_${upstream}.orig.tar.xz"
  [ -f "$tarball" ] || { echo "peer: $tarball missing (tools/setup.sh fetches it)" >&2; exit 1; }
  mkdir -p "$dest/src"
  pats=""
  for f in $files; do pats="$pats */src/SPH/$f.cpp */src/SPH/$f.h"; done
  tmp="$dest/extract.$$"; rm -rf "$tmp"; mkdir -p "$tmp"
  # shellcheck disable=SC2086
  tar -xJf "$tarball" -C "$tmp" --wildcards $pats
  cp "$tmp"/*/src/SPH/* "$dest/src/"; rm -rf "$tmp"
  echo "peer: compiling LAMMPS's SPH package ($files) from $srcver" >&2
  objs=""; pids=""
  for f in $files; do
    mpicxx $flags -I"$dest/src" -I"$hdr" \
      -c "$dest/src/$f.cpp" -o "$dest/$f.o" &
    pids="$pids $!"; objs="$objs $dest/$f.o"
  done
  mpicxx $flags -I"$dest/src" -I"$hdr" \
    -c "$here/peer_attach.cpp" -o "$dest/peer_attach.o" &
  pids="$pids $!"
  for p in $pids; do wait "$p"; done
  # shellcheck disable=SC2086
  mpicxx -shared -o "$lib.tmp" $objs "$dest/peer_attach.o" -llammps
  mv "$lib.tmp" "$lib"
  echo "$flags" > "$dest/flags"
fi
echo "$lib"
