# Two commands on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed

.PHONY: demo test install lint typecheck bench bench-speed docs docs-serve clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip

# Re-install when the project's requirements change.
$(STAMP): $(PY) pyproject.toml constraints.txt
	$(PIP) install -q -c constraints.txt -e ".[test]"
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) -m tpsim.demo

# ruff (lint and format), mypy over tpsim/ (config in pyproject.toml; zero errors), then pytest.
test: $(STAMP)
	$(PY) -m ruff check tpsim tests benchmarks examples docs
	$(PY) -m ruff format --check tpsim tests benchmarks examples docs
	$(PY) -m mypy
	$(PY) -m pytest

typecheck: $(STAMP)
	$(PY) -m mypy

# The documentation site (MkDocs, Material theme) from docs/ into site/; --strict: a broken link or
# a missing page fails. The command pages and the results table are generated (docs/_hooks.py).
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs build --strict --site-dir site

docs-serve: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs serve

# The measurement benchmarks (minutes each, results/*.md); the long ones (accuracy, closed_loop,
# sweeps: tens of minutes to hours) have their own commands, named in each result's envelope. The speed
# benchmarks time today's code (a git worktree of benchmarks/baseline.py's commit) beside the new;
# on a shared machine give them the whole CPU, e.g. make bench BENCH_RUN="/work/bin/heavy --both".
SPEED_BENCHMARKS := model_speed sumo_overhead hw_speed sweep_speed
BENCHMARKS := io_speed model_speed sumo_overhead hw_speed sweep_speed stats_real_vs_synthetic
BENCH_RUN ?= nice -n 10

bench: $(STAMP)
	for b in $(BENCHMARKS); do BENCH_RUN='$(BENCH_RUN)' $(BENCH_RUN) $(PY) -m benchmarks.$$b || exit 1; done

bench-speed: $(STAMP)
	for b in $(SPEED_BENCHMARKS); do BENCH_RUN='$(BENCH_RUN)' $(BENCH_RUN) $(PY) -m benchmarks.$$b || exit 1; done

clean:
	rm -rf $(VENV) build site *.egg-info .pytest_cache .ruff_cache .mypy_cache
