"""Reasoners: what decides the next tool call. One registry: the ``pigey.reasoners`` entry points
(:data:`base.REASONERS`)."""
