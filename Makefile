# Two commands on a fresh machine:
#   make demo   set up, then run the main job
#   make test   set up, then run the test suite (what CI runs)
.PHONY: setup demo test test-slow bench lint clean

VENV := .venv
PY := $(VENV)/bin/python
PYTEST_FLAGS ?=

setup:
	@bash scripts/setup.sh

demo: setup
	$(VENV)/bin/pigey smoke

test: setup
	$(PY) -m pytest -m "not slow" $(PYTEST_FLAGS)

test-slow: setup
	$(PY) -m pytest -m slow $(PYTEST_FLAGS)

bench: setup
	$(VENV)/bin/pigey bench rpc --json

clean:
	rm -rf $(VENV) .pytest_cache

lint: setup
	$(VENV)/bin/ruff check protocol pigey services tests
	$(VENV)/bin/ruff format --check protocol pigey services tests
