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


def _producers():
    """Every job of a full build as ``{job: (benchmark file, [jobs it waits for])}``: the
    graph the timing page finds the critical path in."""
    jobs = {}

    def producer(path):
        t, name = Path(path).parent.name, Path(path).stem
        return f"{t}_merge/{name}" if TARGETS[t].studies[name].chunks > 1 else \
            f"{t}_study/{name}"

    for t in TARGETS.values():
        for s, st in t.studies.items():
            deps = [producer(p) for p in _inputs_of(t.name, st.inputs)]
            if st.chunks > 1:
                chunks = [f"{t.name}_chunk/{s}.{k}" for k in range(st.chunks)]
                for c in chunks:
                    jobs[c] = deps
                jobs[f"{t.name}_merge/{s}"] = chunks
            else:
                jobs[f"{t.name}_study/{s}"] = deps
        if rules_exist(f"{t.name}_render"):
            paths = sorted({p for r in (*t.figures.values(), *t.tables.values(),
                                        *([t.values] if t.values else []))
                            for p in _inputs_of(t.name, r.inputs)})
            jobs[f"{t.name}_render/render"] = [producer(p) for p in paths]
    jobs["summary/summary"] = [producer(p) for p in STUDY_DATASETS] + [
        f"{t.name}_render/render" for t in TARGETS.values() if t.values is not None]
    return {j: (f"results/benchmarks/{j}.tsv", deps) for j, deps in jobs.items()}


def rules_exist(name):
    return hasattr(rules, name)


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
