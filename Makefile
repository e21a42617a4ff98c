# SPH3D front door. Each target does the whole set-up on a fresh Debian 12
# machine (Debian packages, the matching LAMMPS headers, the build).
#   make demo    build, then the MARIN dam break (examples/dambreak) on all cores
#   make test    build, then run the test suite
#   make build   just the set-up and the library (build/libsph3d.so)
#   make validate  the validation cases at their default size (long), into docs/validation
#   make stress  the stability map (bench/stability.py), into docs/stability
#   make report  the tables of README.md and docs/ rendered from the results named in docs/results.json
#   make hill-reference  the periodic hill's OpenFOAM reference (installs openfoam; about 13 min)
#   make bench   the benchmarks against LAMMPS's SPH package (builds it on first use), into docs/benchmarks
#                (about 55 min here, half of it the paper's full case); make bench PARTS="peer scaling"
#                runs some parts only (PARTS=hillpaper: the periodic hill at the paper's size, 3-4 hours,
#                not in all); make bench-history reruns the commits of the optimisations

# Debian's python3 with the package installed, editable (make setup: tools/setup.sh, pyproject.toml)
PY        ?= $(CURDIR)/.venv/bin/python
NP        ?= $(shell nproc)
BUILD     ?= build
export OMPI_ALLOW_RUN_AS_ROOT = 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM = 1
export OMP_NUM_THREADS = 1

.PHONY: all setup build test demo validate bench bench-history clean install hill-reference stress report

all: build

setup:
	@bash tools/setup.sh > /dev/null

build: setup
	@LSRC=$$(bash tools/setup.sh) && \
	  cmake -S . -B $(BUILD) -DLAMMPS_SOURCE_DIR=$$LSRC > $(BUILD).cmake.log 2>&1 || { cat $(BUILD).cmake.log; exit 1; }
	@cmake --build $(BUILD) -j $(NP)
	@rm -f $(BUILD).cmake.log

test: build
	$(PY) -m pytest -ra tests

demo: build
	@mkdir -p out/dambreak
	$(PY) -W ignore -m sph3d validate dambreak --size default --np $(NP) --workdir out/dambreak \
	  --json out/dambreak/summary.json --plot out/dambreak/heights.png

# the validations at their default size (long: see docs/validation/README.md for
# the measured run times); results go to docs/validation/
VSIZE ?= default
validate: build
	$(PY) -W ignore -m sph3d records --size $(VSIZE) --out docs/validation
	$(PY) -W ignore bench/dambreak_scan.py --convergence 0.08 0.06 0.0275 --np $(NP)

report: setup
	$(PY) -m sph3d report

hill-reference: setup
	$(PY) tools/hill_reference.py --meshes 252x128 378x192

# the stability map: five cases, one knob at a time away from the defaults (about 35 min here),
# into docs/stability/map.json and map.png (docs/stability/README.md reads them)
stress: build
	$(PY) -W ignore bench/stability.py --set full --np $(NP)

PARTS ?= all
bench: build
	$(PY) -W ignore bench/bench.py $(PARTS)

bench-history: build
	$(PY) -W ignore bench/bench.py history

# make install [DESTDIR=staging]: the package, the library and the example decks with the data the
# validations read, so that python3 -m sph3d validate|vtk work from any folder
PKGDIR = $(DESTDIR)/usr/local/lib/python3/dist-packages/sph3d
install: build
	install -d $(PKGDIR) $(PKGDIR)/cases
	install -m 644 python/sph3d/*.py $(PKGDIR)/
	install -m 644 python/sph3d/cases/*.py $(PKGDIR)/cases/
	install -m 755 $(BUILD)/libsph3d.so $(PKGDIR)/
	rm -rf $(PKGDIR)/examples
	cd examples && find . -type f \( -name 'in.*' -o -name '*.lmp' -o -name '*.csv' -o -name '*.json' \
	  -o -name '*.md' -o -name '*.txt' \) -exec install -D -m 644 {} $(PKGDIR)/examples/{} \;

clean:
	rm -rf $(BUILD) out
