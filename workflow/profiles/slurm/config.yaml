# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm):
#   pip install snakemake-executor-plugin-slurm
#   snakemake --profile workflow/profiles/slurm                  everything
#   snakemake ch3 --profile workflow/profiles/slurm              one chapter
# Every study (a sweep of one chapter) is one SLURM job; each target's figures, tables
# and values are one more (its render job). Set your account and partition on the
# command line or here, e.g.
#   --default-resources slurm_account=myproject slurm_partition=compute
# (leave them out where the cluster has defaults). Resources below are measured upper
# bounds on a 2-core machine with a 1.5x margin; runtime in minutes, memory in MB.
executor: slurm
jobs: 40
latency-wait: 60
retries: 1
printshellcmds: true
default-resources:
  runtime: 10
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  numba_warmup:
    # its two processes (threads: 2, rules/warmup.smk)
    cpus_per_task: 2
  ch1_study:
    runtime: 15
    mem_mb: 2000
  ch2_study:
    runtime: 30
    mem_mb: 4000
  ch3_study:
    runtime: 15
    mem_mb: 2000
  ch2_render:
    runtime: 10
    mem_mb: 4000
  summary:
    runtime: 10
    mem_mb: 3000
