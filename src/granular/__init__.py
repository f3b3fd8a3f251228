"""Discrete-element solvers and theory for stress waves in 1D granular chains.

Reproduction of W. Zhang, *Stress Wave Propagation and Tunability in 1D Granular
Systems* (PhD dissertation, dir. J. Xu).

The names users need most are available here (imported on first use, so that
``import granular`` stays light)::

    from granular import sphere_chain, load_materials, run, Record

Layers: :mod:`granular.core` (system arrays, materials, errors), :mod:`granular.laws`
(the link-kind registry and law constructors), :mod:`granular.numerics` (kernel, run,
reference, batch), :mod:`granular.scene` (scene files and builders),
:mod:`granular.measures`, :mod:`granular.io`, :mod:`granular.physics`,
:mod:`granular.studies`, :mod:`granular.figures`.
"""

from __future__ import annotations

import importlib
from typing import Any

from granular.base.version import __version__

_EXPORTS = {
    "System": "granular.core.system",
    "load_materials": "granular.base.materials",
    "Law": "granular.laws.contact",
    "run": "granular.numerics.integrate",
    "Record": "granular.core.settings",
    "Numerics": "granular.core.settings",
    "RunResult": "granular.core.results",
    "run_batch": "granular.numerics.batch",
    "run_reference": "granular.numerics.reference",
    "build_scene": "granular.scene",
    "load_scene": "granular.scene",
    "sphere_chain": "granular.scene.chains",
    "to_dataset": "granular.io.dataset",
    "batch_dataset": "granular.io.dataset",
    "write_netcdf": "granular.io.dataset",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'granular' has no attribute {name!r}")
