"""Time integration: the numba kernel, the production driver with its checks, the
scipy reference path and batches of independent chains."""
