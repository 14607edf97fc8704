"""``pigey eval``: the capability-probe suite over tasks x conditions x trials, scored like the paper.

- :mod:`.suite`: which task files run (suite ids, categories, external files).
- :mod:`.scoring`: binary success per the paper's scoring protocol and the first-failure mode of a
  failed episode, classified from its trace.
- :mod:`.report`: ``results.json`` and ``results.md`` (per-task counts, category x condition
  table, first-failure-mode table, perturbations fired).
- :mod:`.runner`: the episodes themselves, resumable, on one or several simulated stacks.
- :mod:`.executors`: where the workers' stacks run: local processes or Ray actors (``--ray``).
"""

from .runner import EvalOptions, run_eval

__all__ = ["EvalOptions", "run_eval"]
