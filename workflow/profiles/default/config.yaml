# The profile Snakemake reads for every run of this workflow (its "workflow profile").
# A run stopped hard (kill -9, a crash, a full disk) leaves the outputs of its running
# jobs marked incomplete; the next run redoes them instead of stopping with an error.
rerun-incomplete: true
