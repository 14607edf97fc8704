"""The runtime every Pigey service shares: configuration, logging, serving, the entry-point registry.

Bring-up (``pigey up``, ``pigey run``, ``pigey smoke``) is an app: :mod:`apps.up`, :mod:`apps.run`.
"""
