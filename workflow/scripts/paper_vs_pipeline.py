"""Join the chapters' values with config/paper_values.yaml (thin glue)."""

import logging

import yaml

from granular.io import report
from granular.io.paper import load_paper_values, paper_vs_pipeline, write_table

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
merged = {}
for path in snakemake.input["values"]:
    with open(path) as fh:
        merged.update(yaml.safe_load(fh) or {})
df = paper_vs_pipeline(load_paper_values(snakemake.input["paper"]), merged)
write_table(df, snakemake.output["csv"], snakemake.output["md"])
report.write(snakemake.output["html"], report.paper_table_html(df))
logging.info("%d rows, %d with a pipeline value", len(df), int((df.status != "missing").sum()))
