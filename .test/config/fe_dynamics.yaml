# CI configuration of the FE-vs-DEM target (see ch1.yaml): the reduced chain at 0.1 m/s
# only, on its converged mesh (one element through the wall), within about 15 s of CPU.
fe_dynamics:
  sets:
    reduced:
      cases:
        - {velocity: 0.1, n_through: 1}
