"""Typed request and reply messages of every service (one module per service)."""

from . import common, perception, robot_bridge, tamp, vla_server

__all__ = ["common", "perception", "robot_bridge", "tamp", "vla_server"]
