# CI configuration of the numerics study (see ch1.yaml): every scene, three points per
# fixed-step sweep, two DOP853 tolerances, one LSODA and one Radau; one timing per point;
# a batch of two members; the kirigami chain over 2.5 ms (the striker contact and the
# first cell's densification).
numerics:
  repeat: 1
  # no CPU budget: which point a budget stops depends on the machine's speed, and the
  # regression gate compares every point's error
  budget: 1.0e6
  methods:
    verlet: {safety: [100, 400, 1600]}
    yoshida4: {safety: [5, 20, 80]}
    scipy:
      DOP853: {rtol: [1.0e-6, 1.0e-9]}
      LSODA: {rtol: [1.0e-6]}
      Radau: {rtol: [1.0e-4]}
  scenes:
    ch5_batch:
      budget: 1.0e6
      methods:
        verlet: {safety: [100, 400, 1600]}
        yoshida4: {safety: [5, 20, 80]}
        scipy:
          DOP853: {rtol: [1.0e-6, 1.0e-9]}
          LSODA: {rtol: [1.0e-6]}
          Radau: {rtol: [1.0e-4]}
      ch5_map:
        map: {layers: 1, mass: [1, 4], modulus: [10]}
    ch4_kirigami:
      observables: {contacts: [0, 1], ratio: [0, 1]}
      # the CI sweep (the full configuration's scene gives its own)
      methods:
        verlet: {safety: [100, 400, 1600]}
      kirigami:
        duration: 2.5e-3
  # the speed-up against chain length on three short chains, four DOP853 and two LSODA
  # tolerances
  ratio_vs_n:
    counts: [10, 20, 40]
    budget: 1.0e6
    scipy:
      DOP853: {rtol: [1.0e-6, 3.0e-7, 1.0e-7, 3.0e-8]}
      LSODA: {rtol: [1.0e-6, 1.0e-7]}
