"""The timing page (thin glue over granular.io.timing): every job's benchmark, by rule
and by target, with the critical path."""

import logging

from granular.io import report
from granular.io.timing import timing_table, write_timing

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)
df = timing_table(snakemake.params.jobs)
html = write_timing(df, snakemake.output["csv"], snakemake.output["md"])
report.write(snakemake.output["page"], report.page("Where the time goes", html))
logging.info("%d jobs with a benchmark", len(df))
