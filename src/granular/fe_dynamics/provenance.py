"""Scene hashes of FE runs: what a run computed from, never how long it took.

A dataset's ``scene_hash`` tells two runs of the same scene apart from runs of another
one. An FE run's info holds timings of the machine (:data:`TIMING_KEYS`), which differ
between two runs of the same scene, so they are left out.
"""

from __future__ import annotations

import hashlib
import json

__all__ = ["TIMING_KEYS", "fe_hash"]

#: the FE run's info keys that measure the machine, not the scene
TIMING_KEYS = ("ns_per_element_step", "wall_time", "wall_time_s")


def fe_hash(info: dict, **key: object) -> str:
    """The scene hash of an FE run: its info (mesh, step, settings, energy error) and
    ``key`` (the case, materials, striker ...), without the run's timings, so that the
    same scene run twice hashes alike. Values that JSON cannot hold are hashed by their
    ``str``."""
    scene = {k: v for k, v in info.items() if k not in TIMING_KEYS}
    return hashlib.sha256(json.dumps({"fe": scene, **key}, sort_keys=True,
                                     default=str).encode()).hexdigest()
