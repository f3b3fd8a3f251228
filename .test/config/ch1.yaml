# CI configuration of Chapter 1: the same scenes on reduced sweeps, merged over
# config/ch1.yaml by `snakemake --configfile .test/config/*.yaml` (lists are replaced,
# mappings merged). Every rule of the chapter runs; numbers differ from the full
# configuration and are gated by tests/regression/golden/pipeline_ci.json.
ch1:
  speed_sweep:
    exponents: [1.5, 2.0]
    striker_velocities: [1.0e-2, 1.0e-1]
  shock:
    etas: [0.05, 0.5]
    bisection: {lo: 0.1, hi: 0.6, tol: 0.05}
