"""Pigey's apps (top layer; see :mod:`pigey` for the layers): what a user runs.

- :mod:`apps.cli`: the ``pigey`` command.
- :mod:`apps.run`: ``pigey run`` — one episode, on a live stack or an embedded one it starts.
- :mod:`apps.up`, :mod:`apps.smoke`: local bring-up of router + services, and its smoke check.
- :mod:`apps.eval`: ``pigey eval`` — the capability-probe suite, scored like the paper.
- :mod:`apps.bench`: ``pigey bench`` — micro-benchmarks of each layer.

Apps may import anything: the library, every service, the simulator. Nothing imports an app.
"""
