# Contact laws from plane-strain mechanics (target contact_laws; granular.mechanics,
# granular.studies.contact_laws). One cylinder between two rigid frictionless flats,
# quarter section, P2 finite elements. Each family is one dataset of
# results/contact_laws/, an input of the chain rules that use it.
contact_laws:
  mesh:
    grading: 0.15         # element size / distance from the contact point
    n_through: 3          # elements through each annular layer, at least

  families:
    # Chapter 4.1, Figs. 24(a), 28: 6061-T6 tubes, 2R = 19.05 mm (sec. 4.1.1.1). The
    # length is not stated; 19.05 mm (H = 2R, as the Chapter 5 cylinders) is our choice
    # and scales every force.
    tubes_al6061:
      kind: tube
      material: al6061_ch4
      a: 0.01905
      length: 0.01905
      r_over_t: [1, 1.5, 2, 3, 4, 5, 5.77, 7, 8, 10, 12, 14, 16, 18, 20]
      setup_range: 3.0e-4   # m, platen-to-platen of the two-cylinder set-up (sec. 4.1.1.2)
      points: 16
      nonlinear: true       # total Lagrangian: the wall's rotations soften thin rings
      yield_stress: 2.70e+8 # Pa, App. J ("typically around 270 MPa")

    # The text's set-up as it ran it (sec. 4.1.1.1, Fig. 23(b)): the two tubes inside a
    # 3D-printed box of inner width 19.10 mm, rigid frictionless side walls 25 um from
    # each tube (granular.mechanics.box); the chain experiment's guide has 19.50 mm.
    # Chapter 4.1's chains read it beside the free law (ch4_hc readings, `boxed`).
    tubes_al6061_boxed:
      kind: tube
      material: al6061_ch4
      a: 0.01905
      length: 0.01905
      r_over_t: [1, 2, 4, 5.77, 16, 20]
      setup_range: 3.0e-4
      points: 16
      nonlinear: true
      yield_stress: 2.70e+8
      box: {inner: 0.01910, guide: 0.01950}
      chunks: 2             # two jobs (R/t 1st, 4th, 5th and 2nd, 3rd, 6th): the longest
                            # calibration, on the way to every Chapter 4.1 chain

    # Chapter 5 thickness mismatch (sec. 5.1.2, Figs. 46, 47): brass tubes, t1,3 =
    # 3.175 mm (R/t = 3), t2 down to t1,3 / 5.33 (R/t = 16). The chains' contact forces
    # span 0.01 N (a wave's foot) to a few hundred N (the wall), so the curve is sampled
    # log-uniformly over a force range rather than over the set-up's 0.30 mm.
    # A tuning part of modulus E_b/r carries r times less force at a given compression:
    # its links read the brass curve at r times their force, so the tubes of the Type I
    # and II maps (R/t 3-6, r up to 30) are calibrated to 3000 N, the thin ones of the
    # single thickness strategy (r = 1) to 300 N.
    tubes_brass:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [3, 4, 5, 6]
      force_range: [0.01, 3000.0]  # N
      points: 28
      nonlinear: true
      yield_stress: 3.0e+8  # Pa, not stated in the text; a common value for brass
    tubes_brass_thin:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [8, 12, 16]
      force_range: [0.01, 300.0]
      points: 24
      nonlinear: true
      yield_stress: 3.0e+8

    # Chapter 5, the other reading of the outer parts (solid, t1,3 = R): tuning tubes at
    # R/t = t1,3/t2 = 1.33 ... 5.33 (R/t 4 is in tubes_brass), the Type I/II range.
    tubes_brass_solid_outer:
      kind: tube
      material: brass_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [1.33, 1.67, 2, 2.67, 5.33]
      force_range: [0.01, 3000.0]
      points: 28
      nonlinear: true
      yield_stress: 3.0e+8

    # Chapter 5 experiments, configurations 3-5 of Table 9: stainless-steel tubes (R/t = 3,
    # t1,3 = 3.175 mm as the FE model's, our choice) and aluminum tubes of the tuning
    # part at t1,3 / t2 = 0.96, 1.85, 2.45 (R/t = 2.88, 5.55, 7.35); the steel sphere
    # at 0.53 m/s makes larger forces than the brass chains'.
    tubes_steel_ch5:
      kind: tube
      material: steel_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [3]
      force_range: [0.01, 2000.0]
      points: 24
      nonlinear: true
      yield_stress: 2.05e+8  # Pa, a common yield stress of 304 stainless; not stated
    tubes_al_ch5:
      kind: tube
      material: al_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [2.88, 5.55, 7.35]
      force_range: [0.01, 1000.0]
      points: 24
      nonlinear: true
      yield_stress: 2.70e+8  # Pa, 6061-T6 as Chapter 4.1 (App. J); the alloy is not stated
    # the same in the solid reading of the outer parts (t1,3 = R): R/t2 = t1,3/t2 for
    # configurations 4 and 5 (configuration 3's 0.96 would need t2 > R)
    tubes_al_ch5_solid_outer:
      kind: tube
      material: al_ch5
      a: 0.01905
      length: 0.01905
      r_over_t: [1.85, 2.45]
      force_range: [0.01, 1000.0]
      points: 24
      nonlinear: true
      yield_stress: 2.70e+8

    # Chapter 2 core-shell particles, zeta = t/R over the Fig. 8 sweep and the Table 1
    # validation pair (0.55 S-W, 0.57 W-S).
    core_shell_ch2:
      kind: core_shell
      configurations: [S, W, S-W, W-S]
      strong: {material: steel_ch2}
      weak: {material: nylon_ch2}
      a: 0.01905
      length: 0.01905
      zeta: [0.02, 0.03, 0.05, 0.07, 0.1, 0.2, 0.3, 0.5, 0.55, 0.57, 0.7, 1.0, 2.0, 3.0, 5.0]
      force_range: [0.05, 3000.0]  # N, the calibrated range of the chains' links
      fit_range: [5.0, 500.0]      # N, as the Fig. 54 analogue (config/ch2.yaml static)
      points: 40

    # Chapter 2 sandwich particles, zeta* = t2/R over the Fig. 11 sweep.
    sandwich_ch2:
      kind: sandwich
      configurations: [S-W-S, W-S-W]
      strong: {material: steel_ch2}
      weak: {material: nylon_ch2}
      a: 0.01905
      length: 0.01905
      zeta_star: [0.05, 0.07, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0, 3.0, 5.0]
      force_range: [0.05, 3000.0]
      fit_range: [5.0, 500.0]
      points: 40

  # Mesh convergence of the fitted exponent (grading varied at the middle n_through,
  # then n_through at the middle grading).
  mesh_study:
    material: al6061_ch4
    a: 0.01905
    length: 0.01905
    r_over_t: [1, 5.77, 20]
    setup_range: 3.0e-4
    points: 6
    nonlinear: true
    grading: [0.3, 0.15, 0.1]
    n_through: [2, 3, 5]
