"""Policy backends (one file each); the registry that picks one lives in :mod:`services.vla_server.service`."""
