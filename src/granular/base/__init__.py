"""The bottom layer: errors, bounded reading of input files, entry checks, materials.

Nothing here imports another part of the package, so bad input is refused before the
numerical core (numba) is loaded.
"""
