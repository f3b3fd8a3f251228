# Issue 22, phase 2: the elastodynamic FE model (granular.fe_dynamics) against the
# pipeline's point-mass routes on Chapter 4.1's scene (Zhang sec. 4.1.1.2). The chain
# block is shared by every set; `set` chooses the chain and cases the study runs:
#   reduced (default): a short chain at two speeds spanning the text's range, within
#                      about 60 s of CPU (benchmarks/fe_dynamics_mesh.md: its measures
#                      mesh-converged);
#   full:              the text's 20 tubes at its four speeds, mu(16): 2.3 h of CPU in
#                      four jobs, 1 h 18 min on two cores (benchmarks/fe_dynamics_full.md;
#                      the switches about 2.5 h more on two cores), selected by
#                      snakemake fe_dynamics --cores 2 --config 'fe_dynamics={set: full}'
fe_dynamics:
  set: reduced
  chain:
    material: al6061_ch4
    a: 0.01905              # 2R, sec. 4.1.1.1
    length: 0.01905         # as the calibration's
    r_over_t: 20            # the baseline, sec. 4.1.3.1
    mass_ratio: 1
    lowpass: 2.0e+4         # Hz: keeps the ovalisation mode (3.4-3.6 kHz)
    arrival_fraction: 0.5   # arrival: the impulse beyond tube N at half of M v
    record_interval: 5.0e-7 # s
    # the pipeline's default Ch. 4.1 impactor (config/ch4_hc.yaml chain.impactor); in
    # FE an external striker on the local Hertz law, spread over a patch of the first
    # tube's section: the Hertz contact radius of the impact (1.2 mm at 10 m/s), at
    # least patch_min (one contact segment of the coarsest mesh; 0.19 mm at 0.1 m/s)
    sphere: {material: ptfe_ch4, diameter: 0.01588, hertz: equivalent, patch_min: 4.1e-4}
    mesh: {h_contact: 4.0e-4, grading: 0.5}
  sets:
    reduced:
      count: 2
      probe: 2
      duration: 5.0e-4      # s: tube 2's low-passed peak at 370-410 us, and its fall
      # elements through the wall per case: 1 is converged to 0.5 % at 0.1 m/s, 2 is
      # needed at 10 m/s (1 gives F_N 8 % high; benchmarks/fe_dynamics_mesh.md)
      cases:
        - {velocity: 0.1, n_through: 1}
        - {velocity: 10.0, n_through: 2}
      # the ingredient switches (study `switches`) cost about 2.5 min of CPU here: not
      # in the default build (benchmarks/fe_dynamics_switches.md has them measured)
      switches: []
    full:
      count: 20
      probe: 16             # the text's mu(16), sec. 4.1.3.1
      duration: 2.76e-3     # s: (N + 3) x 120 us
      chunks: 4             # one job per velocity (about 30 min of CPU each)
      cases:
        - {velocity: 0.1, n_through: 2}
        - {velocity: 0.5, n_through: 2}
        - {velocity: 1.0, n_through: 2}
        - {velocity: 10.0, n_through: 2}
      switches: [small_strain, guide_19.10mm, guide_19.50mm, bulk_viscosity]
      # the switches' base run: the text's impactor, the PTFE sphere (with a tube
      # impactor the FE's mu(16) hardly moves with velocity), at the two ends of the
      # text's range; one job per velocity: about 2.5 h of CPU each (runs of
      # benchmarks/fe_dynamics_switches_full.md, two side by side: large rotations off
      # 1530 s, each guide 2120 s; bulk viscosity estimated at twice the base's 1600 s)
      switch_impactor: sphere
      switch_velocities: [0.1, 10.0]
      # Table 7 in FE (study `thickness`): mu(16) at the text's other wall thicknesses at
      # 1 m/s, the PTFE sphere; R/t = 20 is the chain study's (one job, about 12 min of
      # CPU; benchmarks/fe_dynamics_full.md has the readings of its peaks)
      thickness: {r_over_t: [2, 4, 16], velocity: 1.0, n_through: 2}
      # Table 3's numerical speeds in FE (study `spheres`): config/ch3.yaml's sensor
      # cases that name V_fe (steel at 0.3 m/s, nylon at 1.654 m/s), axisymmetric, every
      # sphere meshed; contact segments of a / per_radius, a the Hertz contact radius of
      # the striker's impact (0.20 mm steel, 0.49 mm nylon): four meshes, each halving
      # the contact elements, show the speed's convergence. One job, 4271 s of CPU
      # measured (steel a/8 alone 2513 s: 15 360 elements, 1.45 million steps).
      spheres:
        count: 14           # the wall's reflection reaches sphere 10 after its peak
        transits: 14        # run time in units of 2R / V_theory
        record_interval: 2.0e-7
        lowpass: 5.0e+4     # Hz: the second reading, on low-passed sensor forces
        meshes:
          - {per_radius: 1, grading: 0.4}
          - {per_radius: 2, grading: 0.35}
          - {per_radius: 4, grading: 0.3}
          - {per_radius: 8, grading: 0.25}
      # Table 10 in FE (study `table10`): config/ch5.yaml's experimental configurations
      # named here, plane strain, every cylinder meshed, the steel sphere on the 3D
      # Hertz law. Solid ones only (the hollow ones take the table's mass ratio by
      # their density); configuration 2 (steel and nylon, moduli 56 : 1) is beyond the
      # FE's one-penalty contact. Four contact meshes, each halving the elements: the
      # steel-steel contact half-width at 550 N is about 40 um, so the ratio moves
      # with the mesh until the contacts are resolved (200-25 um: 1.26 / 1.15 / 1.04 /
      # 1.01; 12.5 um 0.988, -2.0 %, measured apart: benchmarks/fe_dynamics_tables_3_10.md).
      # One job, about 7700 s of CPU (measured: 100-25 um 2213 s, 12.5 um 5456 s).
      table10:
        configurations: ["1"]
        duration: 3.5e-4    # s: contact 13's first hump has closed (DEM: at 0.28 ms)
        lowpass: 1.0e+5     # Hz: the second reading, on low-passed contact forces
        meshes:
          - {h_contact: 1.0e-4, grading: 0.4}
          - {h_contact: 5.0e-5, grading: 0.3}
          - {h_contact: 2.5e-5, grading: 0.25}
          - {h_contact: 1.25e-5, grading: 0.2}
      # Fig. 7's core-shell chains in FE (study `core_shell`): config/ch2.yaml's chain
      # (the steel sphere at 0.1 m/s, 19.05 mm particles) at its maps.zeta (0.1), S-W and
      # W-S, plane strain, every cylinder meshed in its two layers. 32 particles, not
      # Chapter 2's 100 (the FE's cost grows with the chain): F_m, L_s and V read over
      # contacts 8-20 of every route alike; each run lasts until contact 25's first hump
      # (the last the local speed reads) has closed (exploratory FE runs at 200 um,
      # benchmarks/fe_dynamics_core_shell.md: S-W's peak there at 0.53 ms; W-S, much
      # slower, reaches contact 19 at 1.02 ms). Two contact meshes; by Hertz's line
      # contact the steel-shell contacts' half-width is about 10 um at 43 N, the
      # nylon-shell ones' about 70 um at 30 N (estimates).
      core_shell:
        durations: {S-W: 7.0e-4, W-S: 1.8e-3}  # s (the point masses run twice as long)
        count: 32
        region: [8, 20]
        lowpass: 1.0e+5     # Hz: the second reading, on low-passed contact forces
        meshes:
          - {h_contact: 2.0e-4, grading: 0.4}
          - {h_contact: 1.0e-4, grading: 0.4}
