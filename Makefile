# The two commands of the README. Each one does all set-up itself (idempotent):
# system packages (OSMesa, libusb), a local virtual environment in .venv, the project.
PY := .venv/bin/python
OUT ?= out/demo

.PHONY: demo test setup bench docs-figures mgdb

demo: setup
	$(PY) scripts/demo.py --out $(OUT)

# Everything, the slow end-to-end tests included; the quick loop is
# `pytest -m "not slow"` (README, Tests).
test: setup
	$(PY) -m pytest -q -p no:cacheprovider

setup:
	@bash scripts/setup.sh

# Stage timings against peers, then the cold start of whole commands (first run
# without the database index, second run with it) on a copy of the shipped MGDB.
bench: setup
	$(PY) scripts/bench.py --write docs/performance.md
	rm -rf out/coldstart && mkdir -p out/coldstart && cp -r mgdb out/coldstart/mgdb
	$(PY) -m synth.cli render out/coldstart/capture --pose t_pose --no-progress
	$(PY) scripts/coldstart.py --db out/coldstart/mgdb --scale 5 --capture out/coldstart/capture --write docs/performance.md

mgdb: setup
	rm -rf mgdb && $(PY) -m mgdb_tools.cli generate mgdb --poses all --variants 3 --jitter 10 --mix --seed 1 --height-scales 0.95,1.0,1.08 --thickness-scales 1.0,1.2,1.35 --dedupe-cost 0.1 --jobs 2 --quiet

docs-figures: setup
	$(PY) scripts/make_figures.py
