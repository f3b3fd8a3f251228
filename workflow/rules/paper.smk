# Paper vs pipeline: every number of config/paper_values.yaml beside the pipeline's.


rule paper_vs_pipeline:
    input:
        paper=config["paper_values"],
        values=CHAPTER_VALUES,
    output:
        csv="results/tables/paper_vs_pipeline.csv",
        md="results/tables/paper_vs_pipeline.md",
        html=report("results/report/paper_vs_pipeline.html",
                    caption="../report/paper_vs_pipeline.rst", category="Summary",
                    labels={"page": "paper vs pipeline"}),
    params:
        code=code("granular.io.paper", "paper_vs_pipeline"),
    log:
        "results/logs/paper_vs_pipeline.log",
    conda:
        ENV
    script:
        "../scripts/paper_vs_pipeline.py"
