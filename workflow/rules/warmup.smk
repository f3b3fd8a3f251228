# numba's cache of the kernel, filled once at the start of a build (granular.studies.
# warmup): two jobs started together on a cold cache would both compile it. It is an
# input of every target (rules/targets.smk) and runs first (priority 1000). Given two
# cores it takes both, compiling the kernel's two halves side by side (warm_in_two:
# about two thirds of one process's time), so on two cores no other job starts beside
# it: a study that started beside it would compile the whole kernel a second time, and
# the FE calibrations (priority 50, contact_laws: kernel=False) start right after it.
# (With more cores, other jobs do start beside it.) It is
# not an input of the studies themselves: a job that must wait for it would rerun every
# study when it reruns (or, as an ancient input, hide their own code changes from
# Snakemake).


rule numba_warmup:
    output:
        WARMUP,
    params:
        code=code("granular.studies.warmup", "warmup"),
    # above the sum of the priorities of the jobs that could take its two cores instead
    # (two FE calibrations, 50 each: Snakemake's scheduler maximizes the summed priority
    # of the jobs it starts, so at 100 it started those first)
    priority: 1000
    threads: 2
    log:
        "results/logs/numba_warmup.log",
    benchmark:
        "results/benchmarks/numba_warmup/warmup.tsv"
    conda:
        ENV
    script:
        "../scripts/warmup.py"
