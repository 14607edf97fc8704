"""The LIBERO-PRO backend of the robot bridge (runs from ``.venv-libero``; only this package imports LIBERO)."""
