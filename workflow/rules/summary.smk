# The report's summary pages, made in one job: every number of config/paper_values.yaml
# beside the pipeline's (also as CSV and Markdown), the figure inventory, and the
# numerical checks of every dataset; then the timing page, from every job's benchmark.


rule summary:
    input:
        paper=config["paper_values"],
        values=CHAPTER_VALUES,
        inventory="INVENTORY.md",
        datasets=STUDY_DATASETS,
    output:
        csv="results/tables/paper_vs_pipeline.csv",
        md="results/tables/paper_vs_pipeline.md",
        paper=report("results/report/paper_vs_pipeline.html",
                     caption="../report/paper_vs_pipeline.rst", category="Summary",
                     labels={"page": "paper vs pipeline"}),
        inventory=report("results/report/inventory.html", caption="../report/inventory.rst",
                         category="Summary", labels={"page": "figure inventory"}),
        numerics=report("results/report/numerics.html", caption="../report/numerics.rst",
                        category="Summary", labels={"page": "numerics of every run"}),
    params:
        expect={p: expected(p) for p in STUDY_DATASETS},
        code=[code("granular.io.paper", "summary"), code("granular.io.report", "summary")],
        benchmark="results/benchmarks/summary/summary.tsv",
    log:
        "results/logs/summary.log",
    benchmark:
        "results/benchmarks/summary/summary.tsv"
    conda:
        ENV
    script:
        "../scripts/summary.py"


rule timing:
    input:
        [getattr(rules, t).input for t in CHAPTERS],
        rules.summary.output,
    output:
        md="results/tables/timing.md",
        csv="results/tables/timing.csv",
        page=report("results/report/timing.html", caption="../report/timing.rst",
                    category="Summary", labels={"page": "where the time goes"}),
    params:
        jobs=_producers(),
        targets={t: t for t in CHAPTERS},
        code=code("granular.io.timing", "timing"),
    log:
        "results/logs/timing.log",
    conda:
        ENV
    script:
        "../scripts/timing.py"


SUMMARY_PAGES = [rules.summary.output, rules.timing.output]
