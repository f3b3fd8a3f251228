# Rebuilds every figure and table of W. Zhang, "Stress Wave Propagation and
# Tunability in 1D Granular Systems", from the discrete-element models of src/granular.
#   snakemake --cores 2          everything
#   snakemake ch1 --cores 2      one chapter (ch1, ch2, ...)
#   snakemake --report results/report.html    one self-contained HTML report (after a run)
#
# A chapter is a pair of files, config/<ch>.yaml (its scenes and sweeps) and
# workflow/rules/<ch>.smk (its rules, ending in a rule named <ch>); both are picked up
# here, so adding a chapter touches no shared file.
from pathlib import Path

from snakemake.utils import min_version

min_version("8.0")

CHAPTERS = sorted(p.stem for p in Path("workflow/rules").glob("ch*.smk"))

configfile: "config/config.yaml"
report: "workflow/report/workflow.rst"
for _ch in CHAPTERS:
    configfile: f"config/{_ch}.yaml"


include: "workflow/rules/common.smk"
for _ch in CHAPTERS:
    include: f"workflow/rules/{_ch}.smk"
include: "workflow/rules/paper.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        [getattr(rules, _ch).input for _ch in CHAPTERS],
        rules.paper_vs_pipeline.output,
        REPORT_PAGES,
    default_target: True
