# tiago-ftc — the two set-up commands are `make run` and `make test`.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
DEVSTAMP := $(VENV)/.installed-dev
OUT    ?= results
SCENARIO   ?= mass-on-top
CONTROLLER ?= all
# the suite runs on every core (one file per worker: module fixtures are computed once)
TEST_JOBS  ?= auto

.PHONY: install install-dev test run lint model synthesize simulate evaluate actuator sweep bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

# `make run` installs the runtime dependencies and the mujoco extra (the thesis batch's load
# scenarios run on the MuJoCo plant); `make test` (and lint, bench) add the dev extras (pytest,
# hypothesis, Pinocchio, Dask, SCS, ruff, import-linter).
# --no-compile + compact_venv.py: bytecode for everything but the packages' test suites, and
# CasADi's triplicated shared libraries hard-linked (same files, a third of the disk).
$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet --no-compile -e '.[mujoco]'
	$(BIN)/python scripts/compact_venv.py $(VENV)
	touch $(STAMP)

$(DEVSTAMP): pyproject.toml $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(DEVSTAMP)

install: $(STAMP)

install-dev: $(DEVSTAMP)

# The real-time tests (a servo bus emulated in another process, on the wall clock) run after
# the others, alone: beside a busy suite on two cores they would be testing the machine's load.
# A failed one runs once more: a stall of a shared machine longer than a watchdog's window fails
# a sample for a reason outside the code (a real fault fails both runs).
test: $(DEVSTAMP)
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --dist loadfile -m "not realtime"
	$(BIN)/python -m pytest -q -m realtime --reruns 1 --reruns-delay 2

run: $(STAMP)
	$(BIN)/tiago-ftc run experiments/thesis.yaml --out $(OUT)

model: $(STAMP)
	$(BIN)/tiago-ftc model

synthesize: $(STAMP)
	$(BIN)/tiago-ftc synthesize --variant all --out $(OUT)

simulate: $(STAMP)
	$(BIN)/tiago-ftc simulate --scenario $(SCENARIO) --controller $(CONTROLLER) --out $(OUT)

evaluate: $(STAMP)
	$(BIN)/tiago-ftc evaluate --out $(OUT)

actuator: $(STAMP)
	$(BIN)/tiago-ftc actuator identify --data data/actuator/mx64_torque.csv --onset data/actuator/mx64_onset_tilt.csv \
	  --test data/actuator/mx64_torque_test.csv --out $(OUT)
	for j in pan tilt; do for c in --compensation --no-compensation; do \
	  $(BIN)/tiago-ftc actuator bench --joint $$j $$c --out $(OUT) || exit $$?; done; done

sweep: $(STAMP)
	$(BIN)/tiago-ftc sweep experiments/robustness.yaml --out $(OUT)

bench: $(DEVSTAMP)
	$(BIN)/python benchmarks/bench_synthesis.py
	$(BIN)/python benchmarks/bench_simulation.py
	$(BIN)/python benchmarks/bench_sweep.py
	$(BIN)/python benchmarks/bench_export.py
	$(BIN)/python benchmarks/bench_robots.py
	$(BIN)/python benchmarks/bench_conditions.py
	$(BIN)/python benchmarks/bench_hardware.py
	$(BIN)/python benchmarks/bench_pan_ablation.py
	$(BIN)/python benchmarks/bench_inertia_allowance.py

lint: $(DEVSTAMP)
	$(BIN)/ruff check tiago_ftc tests benchmarks scripts
	$(BIN)/ruff format --check tiago_ftc tests benchmarks scripts
	$(BIN)/lint-imports --no-cache

clean:
	find $(OUT) -mindepth 1 -maxdepth 1 ! -name .gitkeep ! -name README.md -exec rm -rf {} +
