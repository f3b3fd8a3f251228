"""Join the chapters' values with config/paper_values.yaml (thin glue)."""

import yaml

from granular.io.paper import load_paper_values, paper_vs_pipeline, write_table

merged = {}
for path in snakemake.input["values"]:
    with open(path) as fh:
        merged.update(yaml.safe_load(fh) or {})
df = paper_vs_pipeline(load_paper_values(snakemake.input["paper"]), merged)
write_table(df, snakemake.output["csv"], snakemake.output["md"])
