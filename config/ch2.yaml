# Chapter 2 (Zhang sec. 2.1-2.3, App. A-B): chains of composite cylinders.
# Particles are built by granular.physics.composite from the named materials; each particle is
# one body with the Palmgren line contact (Eq. 17) of its effective modulus E_e
# (Eqs. 18, 26, 27), except in the *_layers studies (layer-resolving reduced model).
# The `chain` block is shared: the pipeline merges it into every study's params.
ch2:
  chain:
    a: 0.01905              # outer diameter = length, sec. 2.1.1
    length: 0.01905
    strong: {material: steel_ch2}
    weak: {material: nylon_ch2}
    # parametric studies (sec. 2.1.3): steel sphere 19.05 mm at 0.1 m/s, rigid wall.
    striker: {material: steel_ch2, diameter: 0.01905, velocity: 0.1}
    count: 100              # not stated in the text; ours: long enough for the leading
                            # pulse to leave the train a heavy striker launches
    probes: [50, 80]        # speed between the first-hump force peaks of these contacts
    record_interval: 2.0e-7 # s
    duration_factor: 1.6    # run time / theory travel time over the chain at 1 N
    hump_threshold: 0.2     # first hump: samples above this fraction of the maximum

  # S and W lines of Fig. 8 and the speed-definition investigation.
  references:
    speed_pairs: [[1, 4], [1, 5], [2, 6], [5, 10], [12, 24], [50, 80]]
    text_speed_steel: 2381.0   # m/s, sec. 2.3.1 (FE "S" line): a reference, not a target

  # Fig. 6 (b, c) and Fig. 53: the Table 1 chains (sec. 2.1.4).
  validation:
    velocity: 0.63
    friction: 0.02
    sensors: [1, 4, 7]      # film sensor between particles 1-2, 4-5, 7-8
    # PVC cover between core and shell (sec. 2.1.2): thickness not given; our choice.
    cover: {material: pvc_ch2, thickness: 2.0e-4}
    experiment_ratio: 0.26  # V(W-S)/V(S-W), sec. 2.1.4
    table1:
      - {configuration: S-W, shell: steel_ch2, core: nylon_ch2, a: 0.01905, zeta: 0.55, count: 14}
      - {configuration: W-S, shell: nylon_ch2, core: steel_ch2, a: 0.01905, zeta: 0.57, count: 14}

  # Fig. 7 (a, b, d, e).
  maps:
    zeta: 0.1
    region: [10, 40]        # contacts over which F_m and L_s are summarized

  # Fig. 8(a).
  core_shell_sweep:
    zeta: [0.02, 0.03, 0.05, 0.07, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0, 3.0, 5.0]

  # Fig. 8 with contact laws from mechanics (results/contact_laws/core_shell_ch2.nc;
  # every zeta must be in contact_laws.families.core_shell_ch2.zeta), and the Table 1
  # pair of `validation` without its PVC cover.
  mechanics:
    zeta: [0.02, 0.03, 0.05, 0.07, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0, 3.0, 5.0]
    shell_zeta: 5.0         # the S-W particle whose compression the text reports

  # Fig. 11(a, b).
  sandwich_sweep:
    zeta_star: [0.05, 0.07, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0, 3.0, 5.0]

  # Figs. 9, 10 (reduced layer model).
  core_shell_layers:
    zeta: [5.0, 1.0, 0.1, 0.02]
    window: 2.5e-4          # s of particle 1 response shown
    samples: 600

  # Figs. 12, 13 (reduced layer model).
  sandwich_layers:
    zeta_star: [5.0, 0.5, 0.1, 0.05]
    window: 2.5e-4
    samples: 600

  # Fig. 54 analogue (App. B): two W-S particles (Table 1 zeta) pressed quasi-statically.
  static:
    configuration: W-S
    zeta: 0.57
    piston_velocity: 1.0e-3 # m/s, far below the wave speeds (quasi-static)
    duration: 4.0e-3        # s
    fit_range: [5.0, 500.0] # N

  # Statement thresholds of the reduced-model checks (Figs. 9, 10, 12, 13), ratios of
  # largest deformations of particle 1.
  statements:
    near_zero: 0.1          # "almost zero": below this fraction of the shell's
    overlaps: 0.9           # "overlaps with the shell": above this fraction
    nonzero: 0.02           # "non-zero": above this fraction
    much_smaller: 0.3       # "much smaller"
    about_equal: 0.15       # "overlap each other": relative difference below this
