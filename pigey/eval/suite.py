"""Old import path of :mod:`apps.eval.suite` (see :mod:`pigey.eval`)."""

from apps.eval.suite import CATEGORIES

__all__ = ["CATEGORIES"]
