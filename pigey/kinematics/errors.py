"""Root exception of :mod:`pigey.kinematics`."""

from __future__ import annotations


class KinematicsError(Exception):
    """A kinematic model cannot be built or a query is malformed; the message says what to fix."""
