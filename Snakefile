# Rebuilds every figure and table of W. Zhang, "Stress Wave Propagation and
# Tunability in 1D Granular Systems", from the discrete-element models of src/granular.
#   snakemake --cores 2          everything
#   snakemake ch1 --cores 2      one target (ch1, ch2, ch3, contact_laws, ...)
#   snakemake --report results/report.html    one self-contained HTML report (after a run)
#
# A target (a chapter, or a shared stage such as contact_laws or numerics) is three
# files: config/<t>.yaml (its scenes and sweeps, under the key <t>),
# workflow/schemas/<t>.schema.yaml and workflow/rules/<t>.smk (its rules, ending in a
# rule named <t>). Every .smk of workflow/rules/ except the shared ones below is a
# target, so adding one touches no shared file.
import os
import sys
from pathlib import Path

from snakemake.utils import min_version

# The workflow runs the package beside it (src/granular), installed or not: a clone
# works without `pip install -e .`, and a stale or foreign install (another checkout's
# editable install) cannot stand in for this checkout's code. This process finds it
# first on sys.path; the jobs' script processes through PYTHONPATH, which they inherit
# and which comes before site-packages (Snakemake's script preamble only appends the
# workflow's own paths to sys.path, after any installed package).
_SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, _SRC)
os.environ["PYTHONPATH"] = os.pathsep.join(
    [_SRC, *[p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p and p != _SRC]])

min_version("8.0")

SHARED_RULES = {"common", "paper", "report"}
# stages other chapters take as input (contact_laws) are included first
CHAPTERS = sorted((p.stem for p in Path("workflow/rules").glob("*.smk")
                   if p.stem not in SHARED_RULES),
                  key=lambda t: (t.startswith("ch"), t))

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
