"""Write one HTML page of the report (thin glue over granular.io.report)."""

import logging
from pathlib import Path

import xarray as xr

from granular.io import report

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
kind = snakemake.params.kind
if kind == "table":
    md = Path(snakemake.input[0])
    content = report.page(md.stem, report.markdown_to_html(md.read_text()))
elif kind == "inventory":
    content = report.inventory_html(Path(snakemake.input[0]).read_text())
elif kind == "numerics":
    rows = []
    for path in snakemake.input:
        with xr.open_dataset(path) as ds:
            a = ds.attrs
            rows.append({"dataset": path, "title": a.get("title", ""),
                         **{k: a.get(k) for k in report.NUMERICS_COLUMNS[2:]}})
    content = report.numerics_html(rows)
else:
    raise ValueError(f"unknown report page kind {kind!r}; allowed: table, inventory, numerics")
report.write(snakemake.output[0], content)
logging.info("%s: %s page, %d bytes", snakemake.output[0], kind, len(content))
