"""Old import path of the task-file loader, kept only for callers not yet moved.

The task-file format is the library's :mod:`pigey.task` now; import from there. This re-export
exists for ``tests/test_heldout_tasks.py``, which is being rewritten elsewhere; delete it when that
file imports :func:`pigey.task.load_task`.
"""

from pigey.task import load_task

__all__ = ["load_task"]
