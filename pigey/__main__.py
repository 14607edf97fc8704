"""``python -m pigey``: the ``pigey`` command, which lives in the apps layer (:mod:`apps.cli`).

This launcher is a program, not a library module: nothing imports it, so it is the one allowed
upward import (listed in the import contract's ``ignore_imports``).
"""

from apps.cli import main

raise SystemExit(main())
