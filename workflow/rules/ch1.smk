# Chapter 1: Nesterenko solitary waves (Fig. 1(b)), DEM speed and width against the
# long-wave theory, and damped shock-like waves (Fig. 4(a)).
check_scenes("ch1")

CH1_STUDIES = ["solitary", "speed_sweep", "shock"]


rule ch1_study:
    output:
        "results/ch1/{study}.nc",
    wildcard_constraints:
        study="|".join(CH1_STUDIES),
    params:
        func=lambda w: f"granular.studies.ch1:{w.study}",
        cfg=lambda w: config["ch1"][w.study],
        materials=lambda w: materials_of(config["ch1"][w.study]),
        code=code("granular.studies.ch1", "study"),
    log:
        "results/logs/ch1_{study}.log",
    conda:
        ENV
    script:
        "../scripts/study.py"


rule ch1_fig1b:
    input:
        "results/ch1/solitary.nc",
    output:
        png=report("results/figures/ch1/fig1b.png", caption="../report/ch1_fig1b.rst",
                   category="Chapter 1", subcategory="Figures",
                   labels={"figure": "Fig. 01(b)", "kind": "R"}),
        pdf="results/figures/ch1/fig1b.pdf",
    params:
        func="granular.figures.ch1:fig1b",
        code=code("granular.figures.ch1", "figure"),
    log:
        "results/logs/ch1_fig1b.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch1_fig4a:
    input:
        "results/ch1/shock.nc",
    output:
        png=report("results/figures/ch1/fig4a.png", caption="../report/ch1_fig4a.rst",
                   category="Chapter 1", subcategory="Figures",
                   labels={"figure": "Fig. 04(a)", "kind": "R"}),
        pdf="results/figures/ch1/fig4a.pdf",
    params:
        func="granular.figures.ch1:fig4a",
        code=code("granular.figures.ch1", "figure"),
    log:
        "results/logs/ch1_fig4a.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch1_speed_width:
    input:
        "results/ch1/speed_sweep.nc",
    output:
        png=report("results/figures/ch1/speed_width.png",
                   caption="../report/ch1_speed_width.rst", category="Chapter 1",
                   subcategory="Figures",
                   labels={"figure": "speed and width (added)", "kind": "R"}),
        pdf="results/figures/ch1/speed_width.pdf",
    params:
        func="granular.figures.ch1:fig_speed_width",
        code=code("granular.figures.ch1", "figure"),
    log:
        "results/logs/ch1_speed_width.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch1_table_speed_width:
    input:
        "results/ch1/speed_sweep.nc",
    output:
        multiext("results/tables/ch1/speed_width", ".csv", ".md"),
    params:
        func="granular.figures.ch1:table_speed_width",
        code=code("granular.figures.ch1", "figure"),
    log:
        "results/logs/ch1_table_speed_width.log",
    conda:
        ENV
    script:
        "../scripts/figure.py"


rule ch1_values:
    input:
        "results/ch1/solitary.nc",
        "results/ch1/speed_sweep.nc",
        "results/ch1/shock.nc",
    output:
        "results/ch1/values.yaml",
    params:
        func="granular.figures.ch1:values",
        code=code("granular.figures.ch1", "values"),
    log:
        "results/logs/ch1_values.log",
    conda:
        ENV
    script:
        "../scripts/values.py"


CHAPTER_VALUES.append("results/ch1/values.yaml")
STUDY_DATASETS.extend(expand("results/ch1/{study}.nc", study=CH1_STUDIES))
REPORT_TABLES.append("ch1/speed_width")


rule ch1:
    input:
        rules.ch1_fig1b.output,
        rules.ch1_fig4a.output,
        rules.ch1_speed_width.output,
        rules.ch1_table_speed_width.output,
        rules.ch1_values.output,
