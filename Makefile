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

# The shipped database: the pose library (jittered, mixed, nine body shapes), then every
# 30th frame of the CMU train/ trials on the default body and every 180th on two more
# shapes, each from another frame
# offset (docs/mgdb-format.md, "How the shipped database is built"). Resumable: rerun
# after an interruption without `rm` (MGDB_FRESH=0).
TRAIN_BVH := $(patsubst %,--bvh %,$(sort $(wildcard synth/motion/cmu/train/*.bvh)))
GEN := $(PY) -m mgdb_tools.cli generate mgdb --dedupe-cost 0.1 --jobs 2 --quiet
MGDB_FRESH ?= 1
mgdb: setup
	if [ "$(MGDB_FRESH)" = 1 ]; then rm -rf mgdb; fi
	$(GEN) --poses all --variants 3 --jitter 10 --mix --seed 1 --height-scales 0.95,1.0,1.08 --thickness-scales 1.0,1.2,1.35
	$(GEN) $(TRAIN_BVH) --frames 0::30 --shapes 1x1
	$(GEN) $(TRAIN_BVH) --frames 15::180 --shapes 0.95x1.35
	$(GEN) $(TRAIN_BVH) --frames 105::180 --shapes 1.08x1.2

docs-figures: setup
	$(PY) scripts/make_figures.py
