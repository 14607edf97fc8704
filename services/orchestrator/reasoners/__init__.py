"""Reasoners: what decides the next tool call. One registry, :data:`base.REASONERS`."""
