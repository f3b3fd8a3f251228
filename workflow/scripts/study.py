"""Run one study function of the package and write its dataset (thin glue)."""

import importlib
import logging

from granular.io.dataset import write_netcdf

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
module, func = snakemake.params.func.split(":")
ds = getattr(importlib.import_module(module), func)(snakemake.params.cfg)
write_netcdf(ds, snakemake.output[0])
logging.info("%s: energy error %.2e, stability margin %.0f", snakemake.output[0],
             ds.attrs["energy_error"], ds.attrs["stability_margin"])
