"""Pigey: a closed-loop physical agent orchestrator (CLI, shared service runtime, benchmarks)."""

from pigey_protocol import VERSION as __version__

__all__ = ["__version__"]
