"""The five Pigey services. Each is a pure core plus a factory the shared runtime serves.

They share only :mod:`pigey_protocol` and :mod:`pigey.runtime`; none imports another's internals.
"""
