"""Old import path of ``pigey eval``, kept only for callers not yet moved.

The evaluation harness is an app (:mod:`apps.eval`), above the library; this package is the one
place the library names an app, listed as an ignored import in the import contract
(``pyproject.toml``). It exists for ``tests/test_heldout_tasks.py``, which is being rewritten
elsewhere; delete it when that file imports :mod:`apps.eval`.
"""

from apps.eval import EvalOptions, run_eval

__all__ = ["EvalOptions", "run_eval"]
