"""The orchestrator package's one root exception and its kinds."""

from __future__ import annotations


class OrchestratorError(Exception):
    """The orchestrator cannot do what was asked; the message says what to change."""


class ReasonerError(OrchestratorError):
    """A reasoner could not produce a next step (API failure, unparseable instruction, no tool call)."""


class ToolArgumentError(OrchestratorError):
    """A tool call's arguments do not match the tool's schema."""
