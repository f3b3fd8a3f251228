# numba's cache of the kernel, filled once at the start of a build (granular.studies.
# warmup): two jobs started together on a cold cache would both compile it. It is an
# input of every target (rules/targets.smk) and runs first (priority 100), beside the
# FE calibrations (priority 50, contact_laws: kernel=False), so that on two cores the
# studies that use the kernel start after it and load the compiled code. It is not an
# input of the studies themselves: a job that must wait for it would rerun every study
# when it reruns (or, as an ancient input, hide their own code changes from Snakemake).


rule numba_warmup:
    output:
        WARMUP,
    params:
        code=code("granular.studies.warmup", "warmup"),
    priority: 100
    log:
        "results/logs/numba_warmup.log",
    benchmark:
        "results/benchmarks/numba_warmup/warmup.tsv"
    conda:
        ENV
    script:
        "../scripts/warmup.py"
