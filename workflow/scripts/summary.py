"""The report's summary pages (thin glue): every number of config/paper_values.yaml
beside the chapters' values, the figure inventory, and the numerical checks of every
dataset (each checked to be the one its study wrote)."""

from granular.io.timing import JobClock

clock = JobClock()

with clock.imports():
    import logging
    import sys
    from pathlib import Path

    import yaml

    from granular.base.errors import GranularError
    from granular.io import report
    from granular.io.dataset import open_study
    from granular.io.paper import load_paper_values, paper_vs_pipeline, write_table

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
merged = {}
for path in snakemake.input["values"]:
    with open(path) as fh:
        merged.update(yaml.safe_load(fh) or {})
df = paper_vs_pipeline(load_paper_values(snakemake.input["paper"]), merged)
write_table(df, snakemake.output["csv"], snakemake.output["md"])
report.write(snakemake.output["paper"], report.paper_table_html(df))
logging.info("%d rows, %d with a pipeline value", len(df), int((df.status != "missing").sum()))

report.write(snakemake.output["inventory"],
             report.inventory_html(Path(snakemake.input["inventory"]).read_text()))

rows = []
try:
    for path in snakemake.input["datasets"]:
        a = open_study(path, snakemake.params.expect.get(str(path)), load=False).attrs
        rows.append({"dataset": path, "title": a.get("title", ""),
                     **{k: a.get(k) for k in report.NUMERICS_COLUMNS[2:]}})
except (GranularError, OSError) as exc:
    logging.error("%s", exc)
    sys.exit(f"granular: {exc}")
report.write(snakemake.output["numerics"], report.numerics_html(rows))
clock.write(snakemake.params.get("benchmark"))
