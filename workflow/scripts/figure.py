"""Render one figure or table of the package from its datasets (thin glue).

The function named by ``params.func`` gets the input datasets in order (or, for a
table made from the config alone, ``params.args``), then the output stem; an optional
``params.paper`` (``{id: {value, pm}}`` from config/paper_values.yaml) is passed as the
keyword ``paper``.
"""

import importlib
import logging
from pathlib import Path

import xarray as xr

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
module, func = snakemake.params.func.split(":")
args = list(getattr(snakemake.params, "args", None) or [])
args += [xr.load_dataset(p) for p in snakemake.input]
kwargs = {}
if getattr(snakemake.params, "paper", None) is not None:
    kwargs["paper"] = snakemake.params.paper
stem = Path(snakemake.output[0]).with_suffix("")
getattr(importlib.import_module(module), func)(*args, stem, **kwargs)
logging.info("%s: %s", snakemake.params.func, ", ".join(map(str, snakemake.output)))
