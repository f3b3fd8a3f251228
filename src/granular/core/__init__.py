"""Core data: the :class:`~granular.core.system.System` arrays, materials, errors."""
