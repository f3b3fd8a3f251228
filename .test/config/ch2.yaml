# CI configuration of Chapter 2 (see ch1.yaml): shorter chains, three points per sweep.
ch2:
  chain:
    count: 60
    probes: [30, 50]
  references:
    speed_pairs: [[1, 5], [5, 10], [30, 50]]
  maps:
    region: [10, 30]
  core_shell_sweep:
    zeta: [0.1, 1.0, 5.0]
  mechanics:
    zeta: [0.1, 1.0, 5.0]
  sandwich_sweep:
    zeta_star: [0.1, 1.0]
  core_shell_layers:
    zeta: [5.0, 0.1]
    samples: 200
  sandwich_layers:
    zeta_star: [5.0, 0.1]
    samples: 200
