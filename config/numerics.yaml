# Work-precision study (issue 12): error of each chapter's reported observables
# against CPU time, for velocity Verlet over a step sweep, its fourth-order composition,
# and scipy's solve_ivp over a tolerance sweep, all against DOP853 at rtol 1e-13
# (checked against rtol 1e-12). One entry of `scenes` is one scene of the study (one
# dataset, one figure, rows of the tables); the forms of an entry (scene, composite,
# layered, batch) are described in granular/studies/numerics.py. Adding a scene is one
# entry here.
numerics:
  repeat: 3                  # timings of a short point at most, best kept
  long_call: 0.1             # s: a point whose call takes longer is timed once
  # s of CPU one scipy point may take: a point predicted beyond it from its method's
  # previous, looser point is not run, one that reaches it is stopped; both are kept as
  # "beyond budget" points (a scene may give its own `budget`)
  budget: 2.0
  # scenes with state-carrying links (the kirigami cells' plastic hinges), which scipy
  # cannot integrate: velocity Verlet at verlet_safety, checked at verlet_check_safety
  # (about 21 and 11 times below the kirigami chain's default step; their difference
  # must stay within max_check)
  reference: {rtol: 1.0e-13, check_rtol: 1.0e-12, max_check: 1.0e-8,
              verlet_safety: 12800, verlet_check_safety: 6400}
  # sweeps shared by the scenes (an entry may give its own `methods`)
  methods:
    verlet: {safety: [25, 50, 100, 200, 400, 800, 1600, 3200]}
    yoshida4: {safety: [3, 5, 10, 20, 40, 80, 160]}
    scipy:
      DOP853: {rtol: [1.0e-4, 1.0e-6, 1.0e-7, 1.0e-8, 1.0e-9, 1.0e-10, 1.0e-11, 1.0e-12]}
      LSODA: {rtol: [1.0e-4, 1.0e-6, 1.0e-8, 1.0e-10, 1.0e-12]}
      Radau: {rtol: [1.0e-4, 1.0e-6, 1.0e-8]}
  scenes:
    # Chapters 1 and 3: Hertz spheres (Table 3's chain), steel 20 mm, identical striker at
    # 0.3 m/s, rigid wall; 0.9 ms: the incident wave past contact 15, the wall's
    # reflection not back at it.
    ch3_hertz:
      chapter: "1, 3"
      model: "Hertz spheres, N = 20"
      observables: {contacts: [5, 10, 15], speed: [5, 15]}
      scene:
        name: numerics_hertz
        particles:
          - {shape: sphere, material: steel_t2, diameter: 0.020, count: 20}
        striker: {shape: sphere, material: steel_t2, diameter: 0.020, velocity: 0.3}
        end: {type: wall, material: rigid}
        duration: 0.9e-3
    # Chapter 2: composite cylinders, steel shell on a nylon core (modulus contrast
    # 200/3.55 = 56), zeta = 0.1, as the chapter's sweeps run them (one body per
    # particle, Palmgren law of the effective modulus), N = 40.
    ch2_composite:
      chapter: "2"
      model: "composite cylinders S-W (E_e), N = 40"
      observables: {contacts: [10, 30], speed: [10, 30]}
      composite:
        configuration: S-W
        zeta: 0.1
        count: 40
        chain: &chain2
          a: 0.01905
          length: 0.01905
          strong: {material: steel_ch2}
          weak: {material: nylon_ch2}
          striker: {material: steel_ch2, diameter: 0.01905, velocity: 0.1}
          duration_factor: 1.6
    # Chapter 2's layer-resolving reduced model of the same particles (Figs. 9, 10, 12,
    # 13): linear core bonds 56 times softer than the shell's share, Palmgren contacts;
    # F_ref: the E_e chain's force amplitude at the first contacts (about 50 N).
    ch2_layers:
      chapter: "2"
      model: "composite cylinders S-W, layer-resolving model, N = 20"
      observables: {contacts: [5, 15], speed: [5, 15]}
      layered:
        configuration: S-W
        zeta: 0.1
        count: 20
        F_ref: 50.0
        duration: 1.0e-3
        chain: *chain2
    # Chapter 4.1: hollow 6061-T6 cylinders at R/t = 20 with the FE-calibrated law
    # itself (the tabulated curve of results/contact_laws/tubes_al6061.nc, a rule
    # input; the chain block is ch4_hc's), N = 20, an identical impactor at 1 m/s, rigid
    # wall; 2.4 ms: the incident wave past contact 15 (its force maximum at 2.0 ms), the
    # wall's reflection not back at it (it is at 3.2 ms).
    ch4_hollow:
      chapter: "4.1"
      model: "hollow Al cylinders R/t = 20, FE-calibrated law, N = 20, 1 m/s"
      observables: {contacts: [5, 10, 15], speed: [5, 15]}
      hollow:
        calibration: tubes_al6061
        r_over_t: 20
        count: 20
        velocity: 1.0
        mass_ratio: 1
        form: tabulated
        duration: 2.4e-3
    # Chapter 4.2: the kirigami lantern chain (ch4_kirigami's model, 11 cells) struck
    # with 1.6 J: cells 1 and 2 densify (their strain reaches 0.644, eps_max 0.64), the
    # hinges yield; contact 0 is the striker on the first panel, contact k >= 1 cell k.
    # 11 ms: the force maximum of cell 6 (at 9.7 ms, its largest over the chapter's
    # 40 ms) is passed. Verlet only (see the reference above).
    ch4_kirigami:
      chapter: "4.2"
      model: "kirigami lantern chain, 11 cells, 1.6 J (densification, plastic hinges)"
      observables: {contacts: [0, 1, 2, 6], ratio: [1, 6]}
      # Verlet only, to safety 1600: a 3200 point would be read by no table (below the
      # orders fit's window, finer than every cheapest point) and lie within a few times
      # the reference's resolution
      methods:
        verlet: {safety: [25, 50, 100, 200, 400, 800, 1600]}
      kirigami:
        energy: 1.6
        duration: 11.0e-3
    # Chapter 5 (sec. 5.1): modulus mismatch at ratio 90. Three parts of ten brass
    # cylinders (19.05 mm, Palmgren contacts), the tuning part's E divided by 90; a brass
    # sphere at 0.1 m/s, rigid wall. alpha_c = F3/F1, the force amplitudes between the
    # first two particles of the receiving and of the launching part (contacts 21 and
    # 1); 2.2 ms: every observed contact's first hump is its largest force so far.
    ch5_mismatch:
      chapter: "5"
      model: "modulus mismatch 90, brass cylinders 10 + 10 + 10"
      observables: {contacts: [1, 11, 19, 21], speed: [11, 19], ratio: [1, 21]}
      scene: &mismatch
        name: numerics_mismatch
        particles:
          - {shape: cylinder, material: &brass {E: 103.0e9, rho: 8500.0, nu: 0.34},
             diameter: 0.01905, count: 10}
          - {shape: cylinder, material: {E: 1.14444444e9, rho: 8500.0, nu: 0.34},
             diameter: 0.01905, count: 10}
          - {shape: cylinder, material: *brass, diameter: 0.01905, count: 10}
        striker: {shape: sphere, material: *brass, diameter: 0.01905, velocity: 0.1}
        end: {type: wall, material: rigid}
        duration: 2.2e-3
    # Chapter 5 (sec. 5.2-5.3): one batch of the mass x modulus map, four members as
    # the chapter builds them (config/ch5.yaml `chain`: brass cylinders, elliptical
    # Hertz sphere striker, rigid wall), run together at the longest member's length.
    ch5_batch:
      chapter: "5"
      model: "batch of 4 Chapter 5 chains, m ratio 1, 4 x E ratio 10, 90"
      observables: {contacts: [1, 21], ratio: [1, 21]}
      # the joined system (124 bodies) is costly for the implicit and tight scipy runs:
      # a budget of its own, above the CPU of its best scipy points (DOP853 at 1e-7,
      # LSODA at 1e-8); DOP853 below 1e-8 (except 1e-10) is not swept: joined, its error
      # stalls there (the RMS norm over the batch) and no table reads those points
      budget: 4.0
      methods:
        verlet: {safety: [25, 50, 100, 200, 400, 800, 1600, 3200]}
        yoshida4: {safety: [3, 5, 10, 20, 40, 80, 160]}
        scipy:
          DOP853: {rtol: [1.0e-4, 1.0e-6, 1.0e-7, 1.0e-8, 1.0e-10]}
          LSODA: {rtol: [1.0e-4, 1.0e-6, 1.0e-8, 1.0e-10]}
          Radau: {rtol: [1.0e-4, 1.0e-6]}
      ch5_map:
        map: {layers: 1, mass: [1, 4], modulus: [10, 90]}
    # Control: the Hertz chain's geometry with a smooth law F = k d^6 (C5 at touch)
    # and a free end: here the fourth-order composition shows its order, which the
    # Hertz (C1 at touch) and Palmgren contacts of the chapters limit.
    control_n6:
      chapter: "control"
      model: "smooth contacts F = k d^6 (control), N = 20"
      observables: {contacts: [5, 10, 15], speed: [5, 15]}
      scene:
        name: numerics_control_n6
        particles:
          - {shape: sphere, material: steel_t2, diameter: 0.020, count: 20,
             contact: {k: 2.0e32, n: 6}}
        striker: {shape: sphere, material: steel_t2, diameter: 0.020, velocity: 0.3,
                  contact: {k: 2.0e32, n: 6}}
        end: {type: free}
        duration: 1.2e-3
  # Issue 24: the default's speed-up over scipy and LAMMPS at equal error against chain
  # length, on the Hertz scene above scaled to N particles (duration and observed
  # contacts scaled with N). The pipeline runs these lengths (the cost grows about as
  # N^2); benchmarks/bench_ratio_vs_n.py runs 20, 200, 2000.
  # Half-decade tolerances, so that the best scipy point is not far more accurate than
  # the default it is compared with.
  ratio_vs_n:
    scene: ch3_hertz
    counts: [20, 40, 80]
    scipy:
      DOP853: {rtol: [1.0e-5, 3.0e-6, 1.0e-6, 3.0e-7, 1.0e-7, 3.0e-8, 1.0e-8]}
      LSODA: {rtol: [1.0e-5, 3.0e-6, 1.0e-6, 3.0e-7, 1.0e-7, 3.0e-8, 1.0e-8]}
    budget: 5.0
