# Chapter 3: equivalent systems of Hertzian sphere chains (Zhang sec. 3.1-3.2, App. D-F):
# Tables 3-5, Figs. 16, 18, 20, 22, 56, 57, 59, 60, and the equivalence errors.

check_scenes("ch3")

CH3_STUDIES = ["sensor", "groups", "decay"]


# {id: {value, pm}} for the tables and Fig. 16 (Tables 3-5); never for a study
CH3_PAPER = paper_values_of("ch3")


rule ch3_study:
    output:
        "results/ch3/{study}.nc",
    wildcard_constraints:
        study="|".join(CH3_STUDIES),
    params:
        func=lambda w: f"granular.studies.ch3:{w.study}",
        cfg=lambda w: config["ch3"][w.study],
        materials=lambda w: materials_of(config["ch3"][w.study]),
        code=code("granular.studies.ch3", "study"),
    log:
        "results/logs/ch3_{study}.log",
    conda:
        ENV
    script:
        "../scripts/study.py"


STUDY_DATASETS.extend(expand("results/ch3/{study}.nc", study=CH3_STUDIES))
CH3_KINDS = {"fig16": "S", "fig18": "R", "fig20": "R", "fig22": "R", "fig56": "R",
             "fig57": "R", "fig59": "R", "fig60": "R"}


rule ch3_fig16:
    input:
        "results/ch3/sensor.nc",
    output:
        png=report("results/figures/ch3/fig16.png", caption="../report/ch3_fig16.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 16", "kind": CH3_KINDS["fig16"]}),
        pdf="results/figures/ch3/fig16.pdf",
    params:
        func="granular.figures.ch3:fig16",
        paper=CH3_PAPER,
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig16.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig18:
    input:
        "results/ch3/groups.nc",
        "results/ch3/sensor.nc",
    output:
        png=report("results/figures/ch3/fig18.png", caption="../report/ch3_fig18.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 18", "kind": CH3_KINDS["fig18"]}),
        pdf="results/figures/ch3/fig18.pdf",
    params:
        func="granular.figures.ch3:fig18",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig18.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig20:
    input:
        "results/ch3/groups.nc",
    output:
        png=report("results/figures/ch3/fig20.png", caption="../report/ch3_fig20.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 20", "kind": CH3_KINDS["fig20"]}),
        pdf="results/figures/ch3/fig20.pdf",
    params:
        func="granular.figures.ch3:fig20",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig20.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig22:
    input:
        "results/ch3/groups.nc",
    output:
        png=report("results/figures/ch3/fig22.png", caption="../report/ch3_fig22.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 22", "kind": CH3_KINDS["fig22"]}),
        pdf="results/figures/ch3/fig22.pdf",
    params:
        func="granular.figures.ch3:fig22",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig22.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig56:
    input:
        "results/ch3/sensor.nc",
    output:
        png=report("results/figures/ch3/fig56.png", caption="../report/ch3_fig56.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 56", "kind": CH3_KINDS["fig56"]}),
        pdf="results/figures/ch3/fig56.pdf",
    params:
        func="granular.figures.ch3:fig56",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig56.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig57:
    input:
        "results/ch3/decay.nc",
    output:
        png=report("results/figures/ch3/fig57.png", caption="../report/ch3_fig57.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 57", "kind": CH3_KINDS["fig57"]}),
        pdf="results/figures/ch3/fig57.pdf",
    params:
        func="granular.figures.ch3:fig57",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig57.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig59:
    input:
        "results/ch3/decay.nc",
    output:
        png=report("results/figures/ch3/fig59.png", caption="../report/ch3_fig59.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 59", "kind": CH3_KINDS["fig59"]}),
        pdf="results/figures/ch3/fig59.pdf",
    params:
        func="granular.figures.ch3:fig59",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig59.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_fig60:
    input:
        "results/ch3/groups.nc",
    output:
        png=report("results/figures/ch3/fig60.png", caption="../report/ch3_fig60.rst",
                   category="Chapter 3", subcategory="Figures",
                   labels={"figure": "Fig. 60", "kind": CH3_KINDS["fig60"]}),
        pdf="results/figures/ch3/fig60.pdf",
    params:
        func="granular.figures.ch3:fig60",
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_fig60.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_table:
    input:
        lambda w: "results/ch3/groups.nc" if w.table == "groups" else "results/ch3/sensor.nc",
    output:
        multiext("results/tables/ch3/{table}", ".csv", ".md"),
    wildcard_constraints:
        table="table3|table4|table5|groups",
    params:
        func=lambda w: "granular.figures.ch3:" + (
            "table_groups" if w.table == "groups" else w.table),
        # the dissertation's numbers enter here, beside the DEM's (not in the study)
        paper=lambda w: None if w.table == "groups" else CH3_PAPER,
        code=code("granular.figures.ch3", "figure"),
    log:
        "results/logs/ch3_table_{table}.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch3_values:
    input:
        "results/ch3/sensor.nc",
        "results/ch3/groups.nc",
        "results/ch3/decay.nc",
    output:
        "results/ch3/values.yaml",
    params:
        func="granular.figures.ch3:values",
        code=code("granular.figures.ch3", "values"),
    log:
        "results/logs/ch3_values.log",
    conda:
        ENV
    script:
        "../scripts/values.py"


CHAPTER_VALUES.append("results/ch3/values.yaml")
REPORT_TABLES.extend(["ch3/table3", "ch3/table4", "ch3/table5", "ch3/groups"])


rule ch3:
    input:
        rules.ch3_fig16.output,
        rules.ch3_fig18.output,
        rules.ch3_fig20.output,
        rules.ch3_fig22.output,
        rules.ch3_fig56.output,
        rules.ch3_fig57.output,
        rules.ch3_fig59.output,
        rules.ch3_fig60.output,
        expand("results/tables/ch3/{table}.{ext}",
               table=["table3", "table4", "table5", "groups"], ext=["csv", "md"]),
        rules.ch3_values.output,
