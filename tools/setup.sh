#!/usr/bin/env bash
# Installs what SPH3D needs on Debian 12 and fetches the LAMMPS headers that
# match the installed liblammps (the Debian source package of the same version).
# Idempotent: a second run only checks. Prints the header directory last.
set -euo pipefail

cache="${SPH3D_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/sph3d}"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

pkgs="lammps liblammps-dev python3-lammps openmpi-bin libopenmpi-dev cmake g++ make
      python3-pytest python3-numpy python3-mdanalysis python3-matplotlib python3-meshio xz-utils dpkg-dev time
      python3-venv python3-setuptools python3-wheel"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing Debian packages:$missing" >&2
  $SUDO apt-get update -q >&2
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing >&2
fi

# The source package of exactly the installed binary version (a binNMU suffix +bN
# does not change the source).
binver=$(dpkg-query -W -f='${Version}' liblammps0 2>/dev/null || dpkg-query -W -f='${Version}' 'liblammps0:*')
srcver=${binver%+b[0-9]*}
upstream=${srcver%-*}
upstream=${upstream#*:}
dest="$cache/$srcver"
if [ ! -f "$dest/src/version.h" ] || [ ! -d "$dest/src/fmt" ]; then
  mkdir -p "$cache"
  tarball="$cache/lammps_${upstream}.orig.tar.xz"
  if [ ! -f "$tarball" ]; then
    if ! apt-get source --print-uris lammps="$srcver" 2>/dev/null | grep -q orig.tar; then
      echo "setup: enabling deb-src entries for the configured Debian sources" >&2
      for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && $SUDO sed -i -E 's/^Types: deb$/Types: deb deb-src/' "$f"
      done
      if [ -f /etc/apt/sources.list ]; then
        grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > /tmp/sph3d-src.list || true
        [ -s /tmp/sph3d-src.list ] && $SUDO cp /tmp/sph3d-src.list /etc/apt/sources.list.d/sph3d-src.list
      fi
      $SUDO apt-get update -q >&2
    fi
    (cd "$cache" && apt-get source --download-only lammps="$srcver" >&2)
  fi
  tmp="$cache/extract.$$"
  rm -rf "$tmp"; mkdir -p "$tmp"
  # only the headers (and fmt) are needed to build SPH3D
  tar -xJf "$tarball" -C "$tmp" --wildcards '*/src/*.h' '*/src/fmt/*'
  rm -rf "$dest"; mkdir -p "$dest"
  mv "$tmp"/*/src "$dest/src"
  rm -rf "$tmp"
  echo "$srcver" > "$dest/debian-version"
fi
# The Python layer, editable, in the checkout's .venv: Debian's python3 with its packages
# (--system-site-packages: python3-lammps, numpy, MDAnalysis), pyproject.toml's package on top, so that
# bench/ and tools/ import sph3d with nothing on sys.path. Offline: no index, no build isolation.
repo="$(cd "$(dirname "$0")/.." && pwd)"
if ! "$repo/.venv/bin/python" -c "import sph3d, lammps" >/dev/null 2>&1 || \
   [ "$("$repo/.venv/bin/python" -c 'import sph3d, os; print(os.path.dirname(sph3d.__file__))' 2>/dev/null)" != "$repo/python/sph3d" ]; then
  echo "setup: the Python package into $repo/.venv" >&2
  rm -rf "$repo/.venv"
  /usr/bin/python3 -m venv --system-site-packages "$repo/.venv" >&2
  "$repo/.venv/bin/python" -m pip install -q --no-deps --no-build-isolation --no-index -e "$repo" >&2
fi
echo "$dest/src"
