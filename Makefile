# Two commands on a fresh machine:
#   make demo   set up, then run the main job
#   make test   set up, then run the test suite (what CI runs)
.PHONY: setup setup-test setup-libero demo smoke test test-slow bench bench-libero eval-libero libero-bridge lint clean

VENV := .venv
PY := $(VENV)/bin/python
PYTEST_FLAGS ?= --durations=25
# both cores: one worker per core, a test file's cases on one worker (its module fixtures, such as a started
# stack, start once), the longest files first (tests/conftest.py LONGEST_FIRST; xdist's own reordering by
# test count would leave the long integration files, which have few tests, to the end); TEST_WORKERS=0 runs
# in one process
TEST_WORKERS ?= 2
XDIST := $(if $(filter 0,$(TEST_WORKERS)),,-n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder)

setup:
	@bash scripts/setup.sh

demo: setup
	$(VENV)/bin/pigey run --task PP3

smoke: setup
	$(VENV)/bin/pigey smoke

setup-test:
	@bash scripts/setup.sh --test

# LIBERO-PRO: .venv-libero (its own MuJoCo 3 environment), the bridge served from it, the benchmark.
setup-libero:
	@bash scripts/setup.sh --libero

libero-bridge: setup-libero
	PIGEY_ROBOT_BACKEND=libero .venv-libero/bin/pigey serve robot_bridge

eval-libero: setup-libero
	$(VENV)/bin/pigey eval --suite libero-pro --trials 1 --out runs/libero-pro

bench-libero: setup-libero
	$(VENV)/bin/pigey bench libero --json

test: setup-test
	$(PY) -m pytest -m "not slow" $(XDIST) $(PYTEST_FLAGS)

# marked slow, each beside the faster test in `make test` that keeps its contract covered:
#   test_eval_ray: the CLI --ray auto vs --workers 2 comparison over PP, the 2-trial PP3 run on actors vs local
#     workers, a LIBERO-PRO episode on an actor (make test keeps the executor registry, the Ray flags' and a GPU
#     request's refusals on a real local cluster, and run_eval's executor-independent resume in test_eval)
#   test_heldout_tasks: the episodes of 41 of the 49 held-out files (the first file of each category that is
#     not a known failure runs its episode, eight in all, and every file's instruction is read by the reader)
#   test_libero: goal_swap/8 and spatial_swap/0 solved by the analytic tools (object_swap/1 stays)
#   test_libero_vla: goal_swap/8 and spatial_swap/0 scripted rollouts, the two-subgoal case (object_swap/1 stays)
#   test_tamp_sim: the 95 % pick-and-place rate over 100 seeded trials (the file's single-episode tests stay)
test-slow: setup-test
	$(PY) -m pytest -m slow $(XDIST) $(PYTEST_FLAGS)

bench: setup
	for target in rpc sim perception tamp vla episode parser; do $(VENV)/bin/pigey bench $$target --json; done

clean:
	rm -rf $(VENV) .venv-libero .pytest_cache

lint: setup
	$(VENV)/bin/ruff check protocol pigey services apps tests
	$(VENV)/bin/ruff format --check protocol pigey services apps tests
