# The two commands a user needs are `make demo` and `make test`; both install first.
SHELL := /bin/bash
# The interpreter .venv is made from: empty picks python3, python3.12 or python3.11,
# whichever is CPython 3.11/3.12 (the ROS 2 Jazzy wheels exist for those only).
PYTHON ?=
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
JOBS ?= 2

.PHONY: install bytecode demo test lint bench clean screenshots which-python

install: $(STAMP)

$(STAMP): pyproject.toml
	@$(SHELL) tools/wheel-python.sh venv $(VENV) $(PYTHON)
	@# pip's notes about this machine's optional local indexes are noise; errors still show.
	set -o pipefail; $(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[test]' 2>&1 \
		| { grep -v 'is ignored: it is neither a file nor a directory' || true; }
	@touch $(STAMP)

# catkinpy's own bytecode, written ahead: an environment with PYTHONDONTWRITEBYTECODE=1 (this
# project's CI machine has it) otherwise compiles every imported catkinpy module again in every
# command and node process (~40 ms of each `catkinpy --help`). Only stale files are compiled.
bytecode: install
	@$(BIN)/python -m compileall -q catkinpy

# The interpreter `make install` would make .venv from (or why there is none).
which-python:
	@$(SHELL) tools/wheel-python.sh pick $(PYTHON)

demo: bytecode
	$(BIN)/python -m catkinpy.demo

# Lint first: CI runs exactly this target, so ruff and mypy --strict are checked there too.
test: bytecode lint
	$(BIN)/python -m pytest -n $(JOBS) --timeout=300 tests

lint: install
	$(BIN)/ruff check .
	$(BIN)/mypy

bench: bytecode
	$(BIN)/python -m benchmarks

clean:
	rm -rf $(VENV) build dist .pytest_cache .mypy_cache .ruff_cache

# The docs' screenshots of the web views (docs/images/web-*.png), taken by the browser tests.
screenshots: install
	CATKINPY_DOCS_SCREENSHOTS=1 $(BIN)/python -m pytest -q --timeout=300 tests/web/test_views.py
