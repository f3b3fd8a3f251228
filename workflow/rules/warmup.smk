# numba's cache of the kernel, filled once before the study jobs: two jobs started
# together on a cold cache would both compile it (granular.studies.warmup). The studies
# of every target with kernel=True take its flag as an input (common.smk: _warm).


rule numba_warmup:
    # first, and on one core: the kernel compiled once into numba's cache (beside the
    # sources), which every later job loads; the FE calibrations run meanwhile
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
